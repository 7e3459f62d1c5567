"""Distances and legs between many points from the station graph (no Dijkstra over the
whole floor per point), against one Dijkstra per point and exact vector clearance."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from helpers import SAMPLE

import scanplan_qgis.navigation as N
from scanplan_qgis.config import PlanConfig
from scanplan_qgis.pipeline import plan


@pytest.fixture(scope="module")
def sample():
    r = plan(str(SAMPLE), PlanConfig(selector="greedy"), route=False)
    rng = np.random.default_rng(0)
    pts = r.observers[rng.choice(len(r.candidates), 80, replace=False)]
    return r.navigation, pts


def _direct(nav, pts, monkeypatch):
    monkeypatch.setattr(N, "DIRECT_MAX", 10**9)
    return N.distances(nav, pts, [str(i) for i in range(len(pts))]).matrix


def _check(nav, pts, dist, direct):
    euclid = np.hypot(*(pts[:, None] - pts[None]).transpose(2, 0, 1))
    m = dist.matrix
    assert np.isfinite(m).all() and (m >= euclid - 1e-9).all()
    # never shorter than the grid's shortest path allows (straight legs beat the grid's
    # 16 directions by at most 2.7 %), and a real path, so never below the true distance
    assert (m >= direct / 1.03 - 1e-9).all()
    nearest = np.argsort(direct + np.diag(np.full(len(pts), np.inf)), axis=1)[:, 0]
    rows = np.arange(len(pts))
    # each point's nearest neighbour is measured as the grid measures it, or straight
    assert (m[rows, nearest] <= direct[rows, nearest] + 1e-9).all()
    for i, j in [(0, 1), (2, 40), (5, 79), (10, 60)]:
        leg = N.station_leg(nav, dist, i, j, pts[i], pts[j])
        xy = shapely.get_coordinates(leg)
        assert np.allclose(xy[0], pts[i]) and np.allclose(xy[-1], pts[j])
        segs = shapely.linestrings(np.stack([xy[:-1], xy[1:]], axis=1))
        assert nav.obstacles.clear(segs, nav.radius * (1 - 1e-6)).all()
        assert leg.length <= m[i, j] + 1e-6  # pulled taut, never longer than its path


def test_station_graph_distances_and_legs(sample, monkeypatch):
    nav, pts = sample
    dist = N.distances(nav, pts, [str(i) for i in range(len(pts))])
    assert dist.stations is not None and dist.stations.pred is None
    _check(nav, pts, dist, _direct(nav, pts, monkeypatch))
    # most pairs come out exactly as one Dijkstra per point has them, or straighter
    close = dist.matrix <= _direct(nav, pts, monkeypatch) * 1.05 + 1e-9
    assert close.mean() > 0.8


def test_far_apart_points_are_joined_across_their_regions(sample, monkeypatch):
    """With the nearest-point search cut short, the regions' borders join the floor."""
    nav, pts = sample
    monkeypatch.setattr(N, "NEAREST", 1)
    monkeypatch.setattr(N, "NEAREST_LIMIT", 1.0)
    monkeypatch.setattr(N, "STRAIGHT_RANGE", 1.0)
    dist = N.distances(nav, pts, [str(i) for i in range(len(pts))])
    assert dist.stations.pred is not None  # the all-points Dijkstra ran
    assert any(not isinstance(h, str) for h in dist.stations.how.values())
    _check(nav, pts, dist, _direct(nav, pts, monkeypatch))


def test_a_big_route_on_the_sample(monkeypatch):
    """More stations than DIRECT_MAX: the pipeline routes them through the station graph,
    with drivable legs."""
    monkeypatch.setattr(N, "DIRECT_MAX", 5)
    import scanplan_qgis.pipeline as P
    monkeypatch.setattr(P, "TAUT_MAX", 5)
    r = plan(str(SAMPLE), PlanConfig(selector="greedy"))
    assert len(r.order) > 5 and all(r.drivable)
    for g in r.legs:
        xy = shapely.get_coordinates(g)
        segs = shapely.linestrings(np.stack([xy[:-1], xy[1:]], axis=1))
        assert r.navigation.obstacles.clear(segs, r.navigation.radius * (1 - 1e-6)).all()


def test_bounded_searches_match_scipy_dijkstra(sample):
    """The nearest-target search and A* give scipy's Dijkstra distances."""
    from scipy.sparse import csgraph

    from scanplan_qgis import nav_graph

    nav, pts = sample
    g = nav.graph
    nodes = np.unique(nav.node_at(pts))
    target_of = np.full(g.shape[0], -1, dtype=np.int64)
    target_of[nodes] = np.arange(len(nodes))
    t, d = nav_graph.nearest_targets(g.indptr, g.indices, g.data, nodes[:10], target_of, 5,
                                     1e9)
    full = csgraph.dijkstra(g, directed=False, indices=nodes[:10])[:, nodes]
    for i in range(10):
        want = np.sort(np.delete(full[i], i))[:5]
        assert np.allclose(d[i], want) and np.allclose(full[i, t[i]], d[i])
    c = nav.centres(np.arange(g.shape[0]))
    search = nav_graph.AStar(g, np.ascontiguousarray(c[:, 0]), np.ascontiguousarray(c[:, 1]))
    for a, b in [(0, 1), (3, 9), (2, 7), (0, 1)]:  # again: the scratch arrays are reused
        path = search.path(nodes[a], nodes[b])
        assert path[0] == nodes[a] and path[-1] == nodes[b]
        length = sum(g[x, y] for x, y in zip(path[:-1], path[1:], strict=True))
        assert length == pytest.approx(full[a, b])


def test_the_heap_grows():
    from scanplan_qgis import nav_graph

    d, n = np.arange(5.0), np.arange(5)
    bd, bn = nav_graph._grow(d, n, 5)
    assert len(bd) == 10 and (bd[:5] == d).all() and (bn[:5] == n).all()


def test_many_points_on_few_nodes(sample):
    """Points sharing graph nodes (two stations in one cell) measure 0 between them
    (plus their offsets) and get legs."""
    nav, pts = sample
    twice = np.vstack([pts[:20], pts[:20] + 0.01])
    dist = N.distances(nav, twice, [str(i) for i in range(len(twice))])
    assert dist.stations is not None
    assert (np.diag(dist.matrix[:20, 20:]) < 0.1).all()
    leg = N.station_leg(nav, dist, 0, 20, twice[0], twice[20])
    assert leg.length < 0.1
    same = N.distances(nav, np.repeat(pts[:1], 40, axis=0), ["p"] * 40)
    assert same.stations is None and (same.matrix == 0).all()
