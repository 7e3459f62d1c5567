"""The integer programme of coverage with columns from two sides and connected
registration, against brute-force enumeration on small instances."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import shapely
from helpers import box_walls, make_plan
from scipy import sparse
from scipy.sparse import csgraph

from scanplan_qgis import exact_requirements
from scanplan_qgis.config import PlanConfig
from scanplan_qgis.pipeline import plan
from scanplan_qgis.requirements import connected_greedy, overlap_graph, seen_from_two_sides


def _instance(rng, n=9, cells=40):
    """Candidates on a line, each seeing a window of cells around its own position, so
    neighbours overlap and far ones do not (like stations along a corridor)."""
    centre = np.sort(rng.uniform(0, cells, n))
    width = rng.uniform(5, 12, n)
    pos = np.arange(cells)
    dense = np.abs(pos[None, :] - centre[:, None]) <= width[:, None]
    dense &= rng.random((n, cells)) < 0.9
    return sparse.csr_matrix(dense), centre


def _goal(matrix, fraction):
    n_t = matrix.shape[1]
    coverable = np.asarray(matrix.sum(axis=0)).ravel() > 0
    g = int(math.ceil(fraction * coverable.sum() - 1e-9))
    return [("all", np.ones(n_t, dtype=bool), g, int(coverable.sum()))]


def _brute(matrix, goals, ok) -> int | None:
    n = matrix.shape[0]
    for k in range(1, n + 1):
        for sub in itertools.combinations(range(n), k):
            covered = np.asarray(matrix[list(sub)].sum(axis=0)).ravel() > 0
            if all((covered & m).sum() >= g for _, m, g, _ in goals) and ok(list(sub)):
                return k
    return None


def _connected(graph):
    def ok(sub):
        idx = np.array(sub)
        return csgraph.connected_components(graph[idx][:, idx], directed=False)[0] == 1
    return ok


@pytest.mark.parametrize("seed", range(12))
def test_connected_minimum_equals_brute_force(seed):
    rng = np.random.default_rng(seed)
    matrix, _ = _instance(rng)
    n = matrix.shape[0]
    graph = overlap_graph(matrix, np.arange(n), 4)
    goals = _goal(matrix, 0.95)
    best = _brute(matrix, goals, _connected(graph))
    res = exact_requirements.solve(matrix, goals, np.zeros(0, np.int64),
                                   np.ones(n, dtype=bool), None, graph, n + 1, 30.0)
    if best is None:
        assert res.stations is None
        return
    assert res.proven and res.stations is not None
    assert len(res.stations) == best
    assert _connected(graph)(list(res.stations))
    # with the optimum as the upper bound, none with fewer exists: proven as is
    again = exact_requirements.solve(matrix, goals, np.zeros(0, np.int64),
                                     np.ones(n, dtype=bool), None, graph, best, 30.0)
    assert again.proven and again.stations is None and again.lower_bound == best


@pytest.mark.parametrize("seed", range(8))
def test_columns_minimum_equals_brute_force(seed):
    """Two columns, each seen by some candidates from random bearings."""
    rng = np.random.default_rng(100 + seed)
    matrix, _ = _instance(rng, n=8)
    n = matrix.shape[0]
    seers = {}
    for k in ("c1", "c2"):
        rows = np.sort(rng.choice(n, size=4, replace=False))
        seers[k] = (rows, rng.uniform(-math.pi, math.pi, len(rows)))
    meetable = {k: v for k, v in seers.items()
                if seen_from_two_sides({k: v}, v[0]) == {k}}
    goals = _goal(matrix, 0.8)
    best = _brute(matrix, goals,
                  lambda sub: len(seen_from_two_sides(meetable, sub)) == len(meetable))
    res = exact_requirements.solve(matrix, goals, np.zeros(0, np.int64),
                                   np.ones(n, dtype=bool), meetable, None, n + 1, 30.0)
    assert res.proven and len(res.stations) == best
    assert seen_from_two_sides(meetable, res.stations) == set(meetable)


def test_forced_stations_stay_and_join():
    rng = np.random.default_rng(7)
    matrix, _ = _instance(rng, n=10)
    n = matrix.shape[0]
    graph = overlap_graph(matrix, np.arange(n), 3)
    forced = np.array([0, n - 1])
    goals = _goal(matrix, 0.7)

    def ok(sub):
        return {0, n - 1} <= set(sub) and _connected(graph)(sub)
    best = _brute(matrix, goals, ok)
    eligible = np.ones(n, dtype=bool)
    eligible[forced] = False
    res = exact_requirements.solve(matrix, goals, forced, eligible, None, graph, n + 1, 30.0)
    if best is None:
        assert res.stations is None
        return
    assert res.proven and len(res.stations) == best and ok(list(res.stations))


def test_connected_greedy_stays_connected_and_meets_the_goal():
    for seed in range(10):
        rng = np.random.default_rng(200 + seed)
        matrix, _ = _instance(rng, n=14, cells=80)
        n = matrix.shape[0]
        graph = overlap_graph(matrix, np.arange(n), 3)
        goals = _goal(matrix, 0.9)
        got = connected_greedy(matrix, graph, goals, np.zeros(0, np.int64),
                               np.ones(n, dtype=bool))
        best = _brute(matrix, goals, _connected(graph))
        if best is None:
            assert got is None
            continue
        assert got is not None and _connected(graph)(got) and len(got) >= best
        covered = np.asarray(matrix[got].sum(axis=0)).ravel() > 0
        assert covered.sum() >= goals[0][2]


def test_plan_with_columns_and_overlap_exactly():
    """Two rooms joined by a door, a column in each: the exact plan meets every
    requirement with no more stations than the greedy one."""
    walls = box_walls(0, 0, 12, 6) + [shapely.LineString([(6, 0), (6, 2.5)]),
                                      shapely.LineString([(6, 3.5), (6, 6)])]
    columns = [shapely.box(2.8, 2.8, 3.2, 3.2), shapely.box(8.8, 2.8, 9.2, 3.2)]
    fp = make_plan(walls=walls, columns=columns, floor=shapely.box(0, 0, 12, 6))
    kw = dict(coverage=0.8, column_views=True, min_overlap=1.0, selector_time_limit=30)
    greedy = plan(fp, PlanConfig(selector="greedy", **kw), route=False)
    exact = plan(fp, PlanConfig(selector="exact", **kw), route=False)
    for r in (greedy, exact):
        assert r.requirements.registered and not r.requirements.columns_unmet
        assert r.selection.coverage >= 0.8 - 1e-9
    assert len(exact.selection.stations) <= len(greedy.selection.stations)
    lb = exact.selection.lower_bound
    assert lb is not None and lb <= len(exact.selection.stations) + 1e-9
    assert "--column-views and --min-overlap" in exact.selection.exact_status


def test_one_station_that_sees_everything_needs_no_partner():
    """No overlap edges at all, but one candidate meets the goal alone: one station."""
    dense = np.zeros((4, 10), dtype=bool)
    dense[0, :3] = dense[1, 3:7] = dense[2, 7:] = True
    dense[3, :] = True
    matrix = sparse.csr_matrix(dense)
    goals = _goal(matrix, 1.0)
    res = exact_requirements.solve(matrix, goals, np.zeros(0, np.int64), np.ones(4, bool),
                                   None, sparse.csr_matrix((4, 4)), 5, 10.0)
    assert res.proven and res.stations.tolist() == [3]
