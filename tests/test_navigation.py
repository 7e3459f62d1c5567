"""The navigation raster's fast paths against the plain ones they replace: clearance from
a distance transform (exact only in a band) against the exact distance of every cell, and
the CSR graph against a graph built move by move."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from helpers import SAMPLE
from plans import random_plan

import scanplan_qgis.navigation as N
import scanplan_qgis.pipeline as P
from scanplan_qgis.config import PlanConfig
from scanplan_qgis.nav_graph import FORWARD


def _exact_clearance(obstacles, on_floor, x0, y0, res, thresholds):
    out = np.zeros(on_floor.shape)
    rr, cc = np.nonzero(on_floor)
    out[rr, cc] = obstacles.distance(np.column_stack((x0 + (cc + 0.5) * res,
                                                      y0 + (rr + 0.5) * res)))
    return out


def _reference_graph(nav):
    """Every move by a plain loop: both centres and the passed-over cells free, and the
    segment keeping the radius from every obstacle (exact, shapely)."""
    free, res = nav.free, nav.res
    ny, nx = free.shape
    edges = {}
    for r, c in zip(*np.nonzero(free), strict=True):
        for (dr, dc), over in FORWARD:
            r2, c2 = r + dr, c + dc
            if not (0 <= r2 < ny and 0 <= c2 < nx and free[r2, c2]):
                continue
            if not all(free[r + a, c + b] for a, b in over):
                continue
            a = (nav.x0 + (c + 0.5) * res, nav.y0 + (r + 0.5) * res)
            b = (a[0] + dc * res, a[1] + dr * res)
            if nav.obstacles.clear(np.array([shapely.LineString([a, b])]), nav.radius)[0]:
                edges[int(nav.node[r, c]), int(nav.node[r2, c2])] = res * math.hypot(dr, dc)
    return edges


def _setup(source, radius):
    cfg = PlanConfig(selector="greedy", robot_radius=radius)
    pre = P.prepare(source, cfg)
    g = pre.grid
    bounds = (g.x0, g.y0, g.x0 + g.shape[1] * g.res, g.y0 + g.shape[0] * g.res)
    return pre, cfg, bounds


@pytest.mark.parametrize("seed", [None, 0, 1, 2, 3])
@pytest.mark.parametrize("radius", [0.0, 0.17, 0.3])
def test_banded_clearance_gives_the_exact_raster(seed, radius, monkeypatch):
    source = str(SAMPLE) if seed is None else random_plan(np.random.default_rng(seed))
    pre, cfg, bounds = _setup(source, radius)
    fast = N.navigation(pre.plan, pre.obstacles, cfg, bounds)
    monkeypatch.setattr(N, "_clearance", _exact_clearance)
    exact = N.navigation(pre.plan, pre.obstacles, cfg, bounds)
    assert (fast.free == exact.free).all() and (fast.loose == exact.loose).all()
    assert fast.graph.nnz == exact.graph.nnz and abs(fast.graph - exact.graph).max() == 0


def test_banded_clearance_is_a_lower_bound_and_exact_near_the_thresholds():
    pre, cfg, bounds = _setup(str(SAMPLE), 0.3)
    res = cfg.nav_resolution
    x0, y0 = bounds[:2]
    nx = int(math.ceil((bounds[2] - x0) / res))
    ny = int(math.ceil((bounds[3] - y0) / res))
    on_floor = N._floor_mask(pre.plan.floor, x0, y0, res, nx, ny)
    th = (0.25, 0.3)
    fast = N._clearance(pre.obstacles, on_floor, x0, y0, res, th)
    exact = _exact_clearance(pre.obstacles, on_floor, x0, y0, res, th)
    assert (fast[on_floor] <= exact[on_floor] + 1e-12).all()
    assert (exact[on_floor] - fast[on_floor]).max() <= 2 * res * (math.sqrt(0.5) + 0.125) + 1e-9
    for t in th:  # every centre the threshold decides is decided as the exact one would
        assert ((fast >= t) == (exact >= t))[on_floor].all()


@pytest.mark.parametrize("seed", [4, 5])
def test_csr_graph_equals_a_move_by_move_graph(seed):
    pre, cfg, bounds = _setup(random_plan(np.random.default_rng(seed)), 0.17)
    nav = N.navigation(pre.plan, pre.obstacles, cfg, bounds)
    ref = _reference_graph(nav)
    coo = nav.graph.tocoo()
    got = {(int(a), int(b)): float(w) for a, b, w in zip(coo.row, coo.col, coo.data,
                                                        strict=True) if a < b}
    want = {(min(a, b), max(a, b)): w for (a, b), w in ref.items()}
    assert got.keys() == want.keys()
    assert all(got[k] == pytest.approx(want[k]) for k in got)
    assert (nav.graph != nav.graph.T).nnz == 0 and nav.graph.has_sorted_indices
