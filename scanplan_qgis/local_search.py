"""Iterated local search for big closed tours: 2-opt and Or-opt over neighbour lists,
kicked by local double bridges.

Ant colony construction costs O(n²) per ant, so past a few hundred stops it spends its
time building tours that 2-opt then mostly undoes. This is the standard alternative for
big instances (Johnson & McGeoch, "The TSP: a case study in local optimization", 1997):
2-opt and Or-opt moves (a segment of 1 to 3 stops moved elsewhere, either way round),
looked for only among each stop's nearest neighbours and only around stops whose
surroundings changed (don't-look bits); then, again and again, a double bridge on a
short stretch of the tour, a local search around its four joints, and the result kept
when it is no longer than the best. Seeded, so a seed gives one route.
"""

from __future__ import annotations

# isort: off
from . import _numba  # noqa: F401  (sets NUMBA_CACHE_DIR before numba loads)

import numba  # noqa: E402
import numpy as np  # noqa: E402
# isort: on

NEIGHBOURS = 10
EPS = 1e-10


@numba.njit(cache=True, inline="always")
def _reverse(tour, pos, i, j):
    """Reverse the tour between positions i and j (circular, inclusive), or the
    complement when shorter: the same cycle either way."""
    n = len(tour)
    length = (j - i) % n + 1
    if 2 * length > n:
        i, j = (j + 1) % n, (i - 1) % n
        length = n - length
    for _ in range(length // 2):
        a, b = tour[i], tour[j]
        tour[i], tour[j] = b, a
        pos[b], pos[a] = i, j
        i = (i + 1) % n
        j = (j - 1) % n


@numba.njit(cache=True)
def _move_segment(tour, pos, i, seg_len, c, rev, scratch):
    """Move the segment of ``seg_len`` stops starting at position i to just after stop c
    (reversed when ``rev``)."""
    n = len(tour)
    k = 0
    for t in range(n - seg_len):  # the rest of the tour, from just after the segment
        x = tour[(i + seg_len + t) % n]
        scratch[k] = x
        k += 1
        if x == c:
            for s in range(seg_len):
                scratch[k] = tour[(i + (seg_len - 1 - s if rev else s)) % n]
                k += 1
    for t in range(n):
        tour[t] = scratch[t]
        pos[scratch[t]] = t


@numba.njit(cache=True)
def _improve_at(d, tour, pos, neigh, a, scratch, stack, top, active):
    """Try the 2-opt and Or-opt moves around stop a; apply the first improving one and
    push the stops it touched. Returns the new stack top and whether it moved."""
    n = len(tour)
    for direction in (1, -1):
        b = tour[(pos[a] + direction) % n]
        dab = d[a, b]
        for c in neigh[a]:
            g1 = dab - d[a, c]
            if g1 <= EPS:
                break
            e = tour[(pos[c] + direction) % n]
            if c == b or e == a:
                continue
            gain = g1 + d[c, e] - d[b, e]
            if gain > EPS:
                if direction == 1:  # a b ... c e  ->  a c ... b e
                    _reverse(tour, pos, pos[b], pos[c])
                else:  # e c ... b a  ->  e b ... c a
                    _reverse(tour, pos, pos[c], pos[b])
                for x in (a, b, c, e):
                    if not active[x]:
                        active[x] = True
                        stack[top] = x
                        top += 1
                return top, True
    # Or-opt: the segment of 1-3 stops starting at a (forward) moved between c and its
    # successor, or between c's predecessor and c, either way round
    for seg_len in range(1, 4):
        if seg_len + 2 >= n:
            break
        i = pos[a]
        first, last = a, tour[(i + seg_len - 1) % n]
        p, q = tour[(i - 1) % n], tour[(i + seg_len) % n]
        removed = d[p, first] + d[last, q] - d[p, q]
        if removed <= EPS:
            continue
        for end in (first, last):
            for c in neigh[end]:
                if removed - d[end, c] <= EPS:
                    break
                # c must lie outside the segment
                off = (pos[c] - i) % n
                if off < seg_len:
                    continue
                for side in (1, -1):
                    c2 = tour[(pos[c] + side) % n]
                    off2 = (pos[c2] - i) % n
                    if off2 < seg_len:
                        continue
                    # between c and c2, with ``end`` next to c
                    other = last if end == first else first
                    added = d[c, end] + d[other, c2] - d[c, c2]
                    if removed - added > EPS:
                        left = c if side == 1 else c2  # the stop the segment follows
                        # forward after ``left`` means first comes next to it
                        rev = (left == c) != (end == first)
                        _move_segment(tour, pos, i, seg_len, left, rev, scratch)
                        for x in (p, q, first, last, c, c2):
                            if not active[x]:
                                active[x] = True
                                stack[top] = x
                                top += 1
                        return top, True
    return top, False


@numba.njit(cache=True)
def _local_search(d, tour, pos, neigh, stack, top, active, scratch):
    while top > 0:
        top -= 1
        a = stack[top]
        active[a] = False
        moved = True
        while moved:
            top, moved = _improve_at(d, tour, pos, neigh, a, scratch, stack, top, active)


@numba.njit(cache=True)
def tour_length(d, tour):
    """Length of the closed tour."""
    s = 0.0
    n = len(tour)
    for k in range(n):
        s += d[tour[k], tour[(k + 1) % n]]
    return s


@numba.njit(cache=True)
def _ils(d, tour, neigh, kicks, window, seed):
    np.random.seed(seed)
    n = len(tour)
    pos = np.empty(n, dtype=np.int64)
    for k in range(n):
        pos[tour[k]] = k
    stack = np.empty(64 * n + 64, dtype=np.int64)
    active = np.ones(n, dtype=np.bool_)
    scratch = np.empty(n, dtype=np.int64)
    for k in range(n):
        stack[k] = tour[k]
    _local_search(d, tour, pos, neigh, stack, n, active, scratch)
    best = tour.copy()
    best_len = tour_length(d, tour)
    if n < 8:
        return best
    w = min(window, n - 1)
    for _ in range(kicks):
        # a double bridge inside a stretch of w + 1 stops: A B C D -> A C B D
        s = np.random.randint(n)
        cuts = np.sort(np.random.choice(w - 1, 3, replace=False) + 1)
        p1, p2, p3 = cuts[0], cuts[1], cuts[2]
        seg = np.empty(w + 1, dtype=np.int64)
        for t in range(w + 1):
            seg[t] = tour[(s + t) % n]
        k = 0
        for lo, hi in ((0, p1), (p2, p3), (p1, p2), (p3, w + 1)):
            for t in range(lo, hi):
                x = seg[t]
                tour[(s + k) % n] = x
                pos[x] = (s + k) % n
                k += 1
        top = 0
        for x in (seg[p1 - 1], seg[p1], seg[p2 - 1], seg[p2], seg[p3 - 1], seg[p3]):
            if not active[x]:
                active[x] = True
                stack[top] = x
                top += 1
        _local_search(d, tour, pos, neigh, stack, top, active, scratch)
        length = tour_length(d, tour)
        if length <= best_len + EPS:
            best_len = min(best_len, length)
            best[:] = tour
        else:
            tour[:] = best
            for k in range(n):
                pos[tour[k]] = k
    return best


def neighbours(d: np.ndarray, k: int = NEIGHBOURS) -> np.ndarray:
    """Each stop's k nearest other stops, nearest first."""
    n = d.shape[0]
    k = min(k, n - 1)
    dd = d + np.diag(np.full(n, np.inf))
    part = np.argpartition(dd, k - 1, axis=1)[:, :k]
    order = np.argsort(np.take_along_axis(dd, part, axis=1), axis=1)
    return np.ascontiguousarray(np.take_along_axis(part, order, axis=1))


def improve(d: np.ndarray, tour: np.ndarray, seed: int = 0, kicks: int | None = None,
            window: int = 50) -> np.ndarray:
    """The closed tour ``tour`` over the matrix ``d`` after iterated local search
    (``kicks`` double bridges, default 20 per stop up to 40,000)."""
    d = np.ascontiguousarray(d, dtype=np.float64)
    n = d.shape[0]
    if n < 5:
        return np.asarray(tour, dtype=np.int64).copy()
    if kicks is None:
        kicks = min(40_000, 20 * n)
    return _ils(d, np.asarray(tour, dtype=np.int64).copy(), neighbours(d), int(kicks),
                int(window), int(seed))
