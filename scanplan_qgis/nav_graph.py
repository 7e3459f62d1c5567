"""The navigation raster's 16-neighbour graph, built straight into CSR arrays.

A move joins two free cell centres when the cells it passes over are free too. Moves that
come near an obstacle are listed first so their segments can be checked exactly; the
graph then keeps every other move. Neighbours are written in increasing flat offset, so
each row's indices come out sorted, and nothing but the CSR arrays is ever allocated at
the size of the graph.
"""

from __future__ import annotations

import math

import numba  # noqa: E402
import numpy as np  # noqa: E402
from scipy import sparse  # noqa: E402

from . import _numba  # noqa: F401  (sets NUMBA_CACHE_DIR before numba loads)

# (dr, dc) of the forward half of the 16 moves, with the cells each move passes over
FORWARD = (
    ((0, 1), ()),
    ((1, 0), ()),
    ((1, 1), ((0, 1), (1, 0))),
    ((1, -1), ((0, -1), (1, 0))),
    ((1, 2), ((0, 1), (1, 1))),
    ((2, 1), ((1, 0), (1, 1))),
    ((1, -2), ((0, -1), (1, -1))),
    ((2, -1), ((1, 0), (1, -1))),
)


def _tables():
    """Per forward move: dr, dc, and up to two passed-over cells (dr, dc, or 0, 0)."""
    t = np.zeros((len(FORWARD), 6), dtype=np.int64)
    for k, ((dr, dc), over) in enumerate(FORWARD):
        t[k, :2] = dr, dc
        for j, (orr, occ) in enumerate(over):
            t[k, 2 + 2 * j:4 + 2 * j] = orr, occ
    return t


MOVE_TABLE = _tables()


@numba.njit(cache=True, nogil=True, inline="always")
def _ok(free, r, c, t, k, sign):
    """The move k from (r, c), forward (sign 1) or backward (-1), joins free cells over
    free cells."""
    ny, nx = free.shape
    dr, dc = sign * t[k, 0], sign * t[k, 1]
    r2, c2 = r + dr, c + dc
    if r2 < 0 or r2 >= ny or c2 < 0 or c2 >= nx or not free[r2, c2]:
        return False
    n_over = 0 if k < 2 else 2
    for j in range(n_over):
        rr, cc = r + sign * t[k, 2 + 2 * j], c + sign * t[k, 3 + 2 * j]
        if not free[rr, cc]:
            return False
    return True


@numba.njit(cache=True, nogil=True)
def _near_moves(free, clearance, t, thresholds):
    """Forward moves whose end cells are both nearer an obstacle than the move's
    threshold: (origin row, origin col, move) each, to be checked exactly."""
    ny, nx = free.shape
    count = 0
    for pass_ in range(2):
        if pass_ == 1:
            out = np.empty((count, 3), dtype=np.int64)
            count = 0
        for r in range(ny):
            for c in range(nx):
                if not free[r, c]:
                    continue
                for k in range(t.shape[0]):
                    if not _ok(free, r, c, t, k, 1):
                        continue
                    near = min(clearance[r, c], clearance[r + t[k, 0], c + t[k, 1]])
                    if near < thresholds[k]:
                        if pass_ == 1:
                            out[count, 0] = r
                            out[count, 1] = c
                            out[count, 2] = k
                        count += 1
    return out


@numba.njit(cache=True, nogil=True)
def _csr(free, node, bad, t, lengths, order):
    """CSR of the graph: every free cell's moves in ``order`` (by flat offset), kept when
    they join free cells and their forward version is not in ``bad`` (bit k of the
    origin cell)."""
    ny, nx = free.shape
    n = 0
    for r in range(ny):
        for c in range(nx):
            if free[r, c]:
                n += 1
    indptr = np.zeros(n + 1, dtype=np.int32)
    total = 0
    for pass_ in range(2):
        if pass_ == 1:
            indices = np.empty(total, dtype=np.int32)
            data = np.empty(total, dtype=np.float64)
        row = 0
        total = 0
        for r in range(ny):
            for c in range(nx):
                if not free[r, c]:
                    continue
                for m in range(order.shape[0]):
                    k, sign = order[m, 0], order[m, 1]
                    if not _ok(free, r, c, t, k, sign):
                        continue
                    if sign == 1:
                        if bad[r, c] & (1 << k):
                            continue
                        r2, c2 = r + t[k, 0], c + t[k, 1]
                    else:
                        r2, c2 = r - t[k, 0], c - t[k, 1]
                        if bad[r2, c2] & (1 << k):
                            continue
                    if pass_ == 1:
                        indices[total] = node[r2, c2]
                        data[total] = lengths[k]
                    total += 1
                row += 1
                if pass_ == 0:
                    indptr[row] = total
    return indptr, indices, data


@numba.njit(cache=True, nogil=True)
def boundary_edges(indptr, indices, data, region, dist):
    """Edges (u < v) between two regions, with the length of the path through them."""
    count = 0
    for pass_ in range(2):
        if pass_ == 1:
            us = np.empty(count, dtype=np.int64)
            vs = np.empty(count, dtype=np.int64)
            cost = np.empty(count)
            count = 0
        for x in range(len(indptr) - 1):
            if region[x] < 0:
                continue
            for e in range(indptr[x], indptr[x + 1]):
                y = indices[e]
                if y > x and region[y] >= 0 and region[y] != region[x]:
                    if pass_ == 1:
                        a, b = (x, y) if region[x] < region[y] else (y, x)
                        us[count] = a
                        vs[count] = b
                        cost[count] = dist[x] + data[e] + dist[y]
                    count += 1
    return us, vs, cost


def build(free: np.ndarray, node: np.ndarray, clearance: np.ndarray, res: float,
          radius: float, exact_clear) -> sparse.csr_matrix:
    """The graph over the free cells (``node`` numbers them in row-major order).

    ``clearance`` is each cell centre's distance to the obstacles, or a lower bound of it;
    a move between two free centres dips at most to sqrt(d² - (L/2)²) from an obstacle,
    so only moves with an end nearer than sqrt(radius² + (L/2)²) are handed to
    ``exact_clear(a, b)`` (segment end points, n x 2 each; True where clear)."""
    t = MOVE_TABLE
    lengths = np.array([res * math.hypot(dr, dc) for (dr, dc), _ in FORWARD])
    thresholds = np.sqrt(radius ** 2 + (lengths / 2) ** 2)
    free = np.ascontiguousarray(free)
    near = _near_moves(free, np.ascontiguousarray(clearance, dtype=np.float64), t, thresholds)
    bad = np.zeros(free.shape, dtype=np.int64)
    if len(near):
        r, c, k = near[:, 0], near[:, 1], near[:, 2]
        a = np.column_stack(((c + 0.5) * res, (r + 0.5) * res))
        b = a + np.column_stack((t[k, 1] * res, t[k, 0] * res))
        hit = ~exact_clear(a, b)
        np.bitwise_or.at(bad, (r[hit], c[hit]), 1 << k[hit])
    # the 16 directed moves by flat offset dr * nx + dc: rows come out sorted
    nx = free.shape[1]
    moves = [(k, s) for k in range(len(FORWARD)) for s in (1, -1)]
    moves.sort(key=lambda m: m[1] * (t[m[0], 0] * nx + t[m[0], 1]))
    order = np.array(moves, dtype=np.int64)
    indptr, indices, data = _csr(free, np.ascontiguousarray(node), bad, t, lengths, order)
    n = len(indptr) - 1
    return sparse.csr_matrix((data, indices, indptr), shape=(n, n))


@numba.njit(cache=True, nogil=True, inline="always")
def _push(heap_d, heap_n, size, d, n):
    i = size
    heap_d[i] = d
    heap_n[i] = n
    while i > 0:
        p = (i - 1) >> 1
        if heap_d[p] <= heap_d[i]:
            break
        heap_d[p], heap_d[i] = heap_d[i], heap_d[p]
        heap_n[p], heap_n[i] = heap_n[i], heap_n[p]
        i = p
    return size + 1


@numba.njit(cache=True, nogil=True, inline="always")
def _pop(heap_d, heap_n, size):
    d, n = heap_d[0], heap_n[0]
    size -= 1
    heap_d[0] = heap_d[size]
    heap_n[0] = heap_n[size]
    i = 0
    while True:
        lch = 2 * i + 1
        if lch >= size:
            break
        c = lch
        if lch + 1 < size and heap_d[lch + 1] < heap_d[lch]:
            c = lch + 1
        if heap_d[i] <= heap_d[c]:
            break
        heap_d[c], heap_d[i] = heap_d[i], heap_d[c]
        heap_n[c], heap_n[i] = heap_n[i], heap_n[c]
        i = c
    return d, n, size


@numba.njit(cache=True, nogil=True)
def _grow(heap_d, heap_n, size):
    """The heap's arrays, twice as long."""
    bigger_d = np.empty(2 * len(heap_d))
    bigger_n = np.empty(2 * len(heap_d), dtype=np.int64)
    bigger_d[:size] = heap_d[:size]
    bigger_n[:size] = heap_n[:size]
    return bigger_d, bigger_n


@numba.njit(cache=True, nogil=True)
def _nearest_from(indptr, indices, data, target_of, src, k, limit, dist, stamp, tag,
                  out_t, out_d):
    """Dijkstra from ``src`` until ``k`` other targets are settled or the distance passes
    ``limit``; ``dist``/``stamp`` are per-thread scratch arrays (``tag`` marks this run's
    entries). Returns how many targets it wrote to out_t/out_d."""
    cap = 16 * 1024
    heap_d = np.empty(cap)
    heap_n = np.empty(cap, dtype=np.int64)
    size = 0
    found = 0
    dist[src] = 0.0
    stamp[src] = tag
    size = _push(heap_d, heap_n, size, 0.0, src)
    while size > 0:
        d, x, size = _pop(heap_d, heap_n, size)
        if d > dist[x] or d > limit:
            if d > limit:
                break
            continue
        t = target_of[x]
        if t >= 0 and x != src:
            out_t[found] = t
            out_d[found] = d
            found += 1
            if found >= k:
                break
        for e in range(indptr[x], indptr[x + 1]):
            y = indices[e]
            nd = d + data[e]
            if stamp[y] != tag or nd < dist[y]:
                stamp[y] = tag
                dist[y] = nd
                if size >= len(heap_d):
                    heap_d, heap_n = _grow(heap_d, heap_n, size)
                size = _push(heap_d, heap_n, size, nd, y)
    return found


@numba.njit(cache=True, parallel=True)
def _nearest_targets(indptr, indices, data, sources, target_of, k, limit, n_threads):
    n = len(indptr) - 1
    m = len(sources)
    out_t = np.full((m, k), -1, dtype=np.int64)
    out_d = np.full((m, k), np.inf)
    per = (m + n_threads - 1) // n_threads
    for th in numba.prange(n_threads):
        dist = np.empty(n)
        stamp = np.full(n, -1, dtype=np.int64)
        for i in range(th * per, min(m, (th + 1) * per)):
            _nearest_from(indptr, indices, data, target_of, sources[i], k, limit, dist,
                          stamp, i, out_t[i], out_d[i])
    return out_t, out_d


def nearest_targets(indptr, indices, data, sources, target_of, k: int, limit: float):
    """For each source node, its ``k`` nearest targets by graph distance (within
    ``limit``): (targets, distances), -1 / inf where fewer were found. One scratch
    distance array per thread, so memory stays a few times the graph's node count."""
    return _nearest_targets(indptr, indices, data, np.asarray(sources, dtype=np.int64),
                            target_of, int(k), float(limit), numba.get_num_threads())


class AStar:
    """Point-to-point shortest paths on one graph, its scratch arrays kept between calls
    (only the entries a search touched are reset, by stamp)."""

    def __init__(self, graph, xs: np.ndarray, ys: np.ndarray) -> None:
        n = graph.shape[0]
        self.graph, self.xs, self.ys = graph, xs, ys
        self.g = np.full(n, np.inf)
        self.pred = np.full(n, -1, dtype=np.int64)
        self.stamp = np.zeros(n, dtype=np.int64)
        self.calls = 0

    def path(self, src: int, dst: int) -> np.ndarray:
        self.calls += 1
        g = self.graph
        return _astar(g.indptr, g.indices, g.data, self.xs, self.ys, int(src), int(dst),
                      self.g, self.pred, self.stamp, self.calls)


@numba.njit(cache=True, nogil=True)
def _astar(indptr, indices, data, xs, ys, src, dst, g, pred, stamp, tag):
    """Shortest path from ``src`` to ``dst`` (A*, straight-line distance as the
    heuristic, which never overestimates on this graph): the nodes from src to dst,
    empty if there is none. ``stamp[x] == tag`` marks entries of this search; a settled
    node is marked by ``-tag``."""
    heap_d = np.empty(16 * 1024)
    heap_n = np.empty(16 * 1024, dtype=np.int64)
    size = 0
    g[src] = 0.0
    pred[src] = -1
    stamp[src] = tag
    size = _push(heap_d, heap_n, size, np.hypot(xs[src] - xs[dst], ys[src] - ys[dst]), src)
    found = False
    while size > 0:
        _, x, size = _pop(heap_d, heap_n, size)
        if stamp[x] == -tag:
            continue
        stamp[x] = -tag
        if x == dst:
            found = True
            break
        for e in range(indptr[x], indptr[x + 1]):
            y = indices[e]
            if stamp[y] == -tag:
                continue
            nd = g[x] + data[e]
            if stamp[y] != tag or nd < g[y] - 1e-12:
                stamp[y] = tag
                g[y] = nd
                pred[y] = x
                if size >= len(heap_d):
                    heap_d, heap_n = _grow(heap_d, heap_n, size)
                size = _push(heap_d, heap_n, size,
                             nd + np.hypot(xs[y] - xs[dst], ys[y] - ys[dst]), y)
    if not found:
        return np.zeros(0, dtype=np.int64)
    count = 1
    x = dst
    while x != src:
        x = pred[x]
        count += 1
    path = np.empty(count, dtype=np.int64)
    x = dst
    for i in range(count - 1, -1, -1):
        path[i] = x
        x = pred[x]
    return path
