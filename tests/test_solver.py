"""HiGHS under a hard deadline: the same answers as milp itself, and a solve that runs
past its limit is stopped."""

from __future__ import annotations

import time

import numpy as np
from scipy.optimize import Bounds, LinearConstraint, milp

from scanplan_qgis import solver


def _knapsack(n=30, seed=0):
    rng = np.random.default_rng(seed)
    w, v = rng.integers(1, 30, n), rng.integers(1, 30, n)
    return (-v.astype(float),), dict(integrality=np.ones(n), bounds=Bounds(0, 1),
                                      constraints=[LinearConstraint(w[None, :], 0, w.sum() / 3)])


def test_same_answer_as_milp():
    args, kw = _knapsack()
    want = milp(*args, **kw)
    got = solver.solve(*args, time_limit=10.0, **kw)
    assert got.status == want.status == 0
    assert got.fun == want.fun and np.allclose(got.x, want.x)


def test_a_solve_past_its_limit_is_stopped(monkeypatch):
    def slow(*a, **k):  # like HiGHS stuck in one long step
        time.sleep(30)

    monkeypatch.setattr(solver, "milp", slow)
    monkeypatch.setattr(solver, "GRACE", 0.5)
    args, kw = _knapsack()
    t0 = time.perf_counter()
    res = solver.solve(*args, time_limit=0.5, **kw)
    assert time.perf_counter() - t0 < 5
    assert res.status == 1 and res.x is None and res.mip_dual_bound is None


def test_a_failing_solve_says_why(monkeypatch):
    def broken(*a, **k):
        raise MemoryError("no room")

    monkeypatch.setattr(solver, "milp", broken)
    args, kw = _knapsack()
    res = solver.solve(*args, time_limit=5.0, **kw)
    assert res.status == 4 and "no room" in res.message and res.x is None
