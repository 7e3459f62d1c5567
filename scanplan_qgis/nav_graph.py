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
