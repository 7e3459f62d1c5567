"""Iterated local search for big routes: a permutation, never longer than where it
started, optimal on small cases (Held-Karp), and the moves it applies are what they say."""

from __future__ import annotations

import numpy as np
import pytest

from scanplan_qgis import local_search, route


def _points(n, seed):
    xy = np.random.default_rng(seed).uniform(0, 5 * np.sqrt(n), (n, 2))
    return np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1))


def _closed(d, tour):
    return float(sum(d[tour[k], tour[(k + 1) % len(tour)]] for k in range(len(tour))))


@pytest.mark.parametrize("seed", range(10))
def test_open_route_by_local_search_equals_held_karp(seed):
    d = _points(12, seed)
    exact = route.held_karp(d)
    closed = np.zeros((13, 13))
    closed[1:, 1:] = d
    start = np.random.default_rng(seed).permutation(13)  # a poor start on purpose
    tour = local_search.improve(closed, start, seed=seed)
    assert sorted(tour.tolist()) == list(range(13))
    assert _closed(closed, tour) == pytest.approx(exact.length, rel=1e-9)


@pytest.mark.parametrize("n", [40, 300])
def test_local_search_never_lengthens_and_keeps_every_stop(n):
    d = _points(n, 7)
    start = np.random.default_rng(1).permutation(n)
    tour = local_search.improve(d, start, seed=3)
    assert sorted(tour.tolist()) == list(range(n))
    assert _closed(d, tour) < _closed(d, start)
    again = local_search.improve(d, tour, seed=3)
    assert _closed(d, again) <= _closed(d, tour) + 1e-9
    # the same seed gives the same route
    assert (local_search.improve(d, start, seed=3) == tour).all()


def test_no_improving_two_opt_move_is_left_among_neighbours():
    """After the search, no 2-opt move between a stop and one of its neighbours helps."""
    n = 200
    d = _points(n, 11)
    tour = local_search.improve(d, np.arange(n), seed=0, kicks=0)
    neigh = local_search.neighbours(d)
    pos = np.empty(n, dtype=int)
    pos[tour] = np.arange(n)
    for a in range(n):
        b = tour[(pos[a] + 1) % n]
        for c in neigh[a]:
            e = tour[(pos[c] + 1) % n]
            if c in (b,) or e == a:
                continue
            assert d[a, b] + d[c, e] - d[a, c] - d[b, e] <= 1e-9


@pytest.mark.parametrize("seed", range(4))
def test_move_segment_moves_it_and_nothing_else(seed):
    rng = np.random.default_rng(seed)
    n = 15
    tour = rng.permutation(n).astype(np.int64)
    pos = np.empty(n, dtype=np.int64)
    pos[tour] = np.arange(n)
    i, length = int(rng.integers(n)), int(rng.integers(1, 4))
    seg = [int(tour[(i + k) % n]) for k in range(length)]
    rest = [int(tour[(i + length + k) % n]) for k in range(n - length)]
    c = rest[int(rng.integers(len(rest)))]
    for rev in (False, True):
        t, p = tour.copy(), pos.copy()
        local_search._move_segment(t, p, i, length, c, rev, np.empty(n, dtype=np.int64))
        want = []
        for x in rest:
            want.append(x)
            if x == c:
                want += seg[::-1] if rev else seg
        assert t.tolist() == want and (p[t] == np.arange(n)).all()


def test_big_routes_skip_the_ants_and_stay_near_the_bound():
    d = _points(400, 5)
    tour = route.best_route(d, seed=0)
    assert tour.method == "ils" and sorted(tour.order.tolist()) == list(range(400))
    assert tour.bound is not None and tour.gap < 0.05  # within 5 % of the 1-tree bound
