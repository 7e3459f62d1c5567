"""What a plan needs beyond coverage: columns seen from two sides, and scans that register.

Columns (``--column-views``): finding a column's centre needs more than seeing it once,
so every controlled column must be seen by two stations whose rays differ by at least 90°.
Registration (``--min-overlap M``): every station shares at least M metres of commonly seen
surface with another, and the overlap graph of all stations is connected, so the scans
register to each other without targets. Both add stations greedily after the selection:
columns by the most columns each new station settles, registration by the fewest
candidates joining the overlap graph's parts (shortest paths in the candidates' overlap
graph). With an exact selector, ``exact_requirements`` then looks for a smaller plan that
meets everything at once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.sparse import csgraph


@dataclass
class Requirements:
    added_for_columns: list[int] = field(default_factory=list)
    columns_unmet: list[str] = field(default_factory=list)  # element ids
    added_for_overlap: list[int] = field(default_factory=list)
    overlap_edges: list[tuple[int, int, float]] = field(default_factory=list)  # obs, obs, m
    registered: bool | None = None  # the overlap graph is connected (None: not asked)
    repaired_count: int | None = None  # stations after the greedy additions
    notes: list[str] = field(default_factory=list)


def _bearings(xy: np.ndarray, centre) -> np.ndarray:
    return np.arctan2(xy[:, 1] - centre[1], xy[:, 0] - centre[0])


def _apart(a: float, b: np.ndarray) -> np.ndarray:
    d = np.abs(a - b) % (2 * math.pi)
    return np.minimum(d, 2 * math.pi - d) >= math.pi / 2 - 1e-9


def column_seers(matrix, observers, columns: dict[str, tuple]) -> dict[str, tuple]:
    """Per column (id -> (centre, target cells)): the observers that see any of its cells
    and their bearings from its centre. ``matrix`` is csc (observers x target cells)."""
    seers = {}
    for k, (centre, cells) in columns.items():
        rows = np.unique(np.concatenate([matrix.indices[matrix.indptr[c]:matrix.indptr[c + 1]]
                                         for c in cells])) if len(cells) else np.zeros(0, int)
        seers[k] = (rows, _bearings(observers[rows], centre))
    return seers


def seen_from_two_sides(seers: dict[str, tuple], stations) -> set[str]:
    """The columns two of ``stations`` see with rays at least 90 degrees apart."""
    chosen = np.asarray(list(stations), dtype=np.int64)
    out = set()
    for k, (rows, ang) in seers.items():
        a = ang[np.isin(rows, chosen)]
        if any(_apart(x, a).any() for x in a):
            out.add(k)
    return out


def column_views(matrix, stations: list[int], observers, columns: dict[str, tuple],
                 eligible: np.ndarray) -> tuple[list[int], list[str]]:
    """Stations to add so that each column (id -> (centre, target cells)) is seen from two
    sides; returns (added observers, columns that cannot be).

    ``matrix`` is csc (observers x target cells)."""
    seers = column_seers(matrix, observers, columns)
    chosen = set(stations)
    added: list[int] = []

    def met(k) -> bool:
        return k in seen_from_two_sides({k: seers[k]}, chosen)

    unmet = [k for k in columns if not met(k)]
    while unmet:
        score: dict[int, int] = {}
        for k in unmet:  # candidates that complete a column with a station it already has
            rows, ang = seers[k]
            have = ang[np.isin(rows, list(chosen))]
            for r, a in zip(rows, ang, strict=True):
                if r not in chosen and eligible[r] and len(have) and _apart(a, have).any():
                    score[int(r)] = score.get(int(r), 0) + 1
        if not score:  # no column has a first view to pair with: give one the first view
            for k in unmet:
                rows, ang = seers[k]
                for r, a in zip(rows, ang, strict=True):
                    if r not in chosen and eligible[r] and _apart(a, ang).any():
                        score[int(r)] = score.get(int(r), 0) + 1
        if not score:
            break
        best = max(score, key=lambda r: (score[r], -r))
        chosen.add(best)
        added.append(best)
        unmet = [k for k in unmet if not met(k)]
    return added, [k for k in columns if not met(k)]


def overlap_graph(matrix, rows: np.ndarray, need_cells: float) -> sparse.csr_matrix:
    """Overlap in target cells between the observers ``rows`` (symmetric, diagonal 0), kept
    where it reaches ``need_cells``."""
    sub = sparse.csr_matrix(matrix[rows], dtype=np.int32)
    ov = (sub @ sub.T).tocsr()
    ov.setdiag(0)
    ov.data[ov.data < need_cells] = 0
    ov.eliminate_zeros()
    return ov


def connect_on(graph: sparse.csr_matrix, stations) -> tuple[list[int], bool]:
    """Candidates to add so that the stations' overlap graph is connected: each time, the
    shortest chain of candidates from the first part to another part (fewest stations).
    ``graph`` is the overlap graph over all observers (edges only between the usable
    ones); returns (added, connected)."""
    chosen = [int(s) for s in stations]
    added: list[int] = []
    while True:
        idx = np.array(chosen, dtype=np.int64)
        n_comp, comp = csgraph.connected_components(graph[idx][:, idx], directed=False)
        if n_comp <= 1:
            return added, True
        first = idx[comp == 0]
        others = set(idx[comp != 0].tolist())
        dist, pred = csgraph.shortest_path(graph, unweighted=True, directed=False,
                                           indices=first, return_predecessors=True)
        reach = [(dist[a, o], a, o) for a in range(len(first)) for o in others
                 if np.isfinite(dist[a, o])]
        if not reach:
            return added, False
        _, a, o = min(reach)
        node = pred[a, o]
        while node >= 0 and node != first[a]:
            if int(node) not in chosen:
                chosen.append(int(node))
                added.append(int(node))
            node = pred[a, node]


def connected_greedy(matrix, graph: sparse.csr_matrix, goals, forced: np.ndarray,
                     eligible: np.ndarray) -> list[int] | None:
    """Greedy that keeps the scans registered as it goes: each new station is the one
    seeing the most still-unseen target cells among the candidates overlapping a station
    already chosen (``graph``: the overlap graph over all observers). When none of them
    adds anything, the best station anywhere joins through the fewest connecting ones.
    Backtracking then drops every station the goals and the connectivity do without.
    Returns None when the goals cannot be met connected."""
    from .selection import _met

    matrix = sparse.csr_matrix(matrix, dtype=bool)
    n_obs, n_t = matrix.shape
    usable = eligible.copy()
    usable[forced] = True
    covered = np.zeros(n_t, dtype=bool)
    chosen: list[int] = []

    def take(rows) -> None:
        for r in rows:
            if r not in chosen:
                chosen.append(int(r))
                covered[matrix.indices[matrix.indptr[r]:matrix.indptr[r + 1]]] = True

    def score() -> np.ndarray:
        out = np.zeros(n_obs)
        for _, mask, g, _ in goals:
            need = g - int((covered & mask).sum())
            if need > 0:
                gain = np.asarray(matrix[:, mask & ~covered].sum(axis=1)).ravel()
                out += np.minimum(gain, need) / max(g, 1)
        out[~usable] = 0
        out[chosen] = 0
        return out

    take(forced.tolist())
    if len(chosen) > 1:
        added, ok = connect_on(graph, chosen)
        if not ok:
            return None
        take(added)
    while not _met(covered, goals):
        s = score()
        if not chosen:
            take([int(np.argmax(s))])
            continue
        near = np.zeros(n_obs, dtype=bool)
        near[np.asarray(graph[chosen].sum(axis=0)).ravel() > 0] = True
        near[chosen] = False
        if (s[near] > 0).any():
            take([int(np.flatnonzero(near)[np.argmax(s[near])])])
            continue
        best = int(np.argmax(s))
        if s[best] <= 0:
            return None
        added, ok = connect_on(graph, chosen + [best])
        if not ok:
            return None
        take([best] + added)
    return _drop_disconnecting(matrix, graph, chosen, set(forced.tolist()), goals)


def _drop_disconnecting(matrix, graph, stations: list[int], keep: set[int],
                        goals) -> list[int]:
    """Backtracking under connectivity: drop stations, least unique first, while the
    goals still hold and the rest stay connected."""
    from .selection import _drop_redundant

    def connected(rest: np.ndarray) -> bool:
        return csgraph.connected_components(graph[rest][:, rest], directed=False)[0] == 1

    return [int(s) for s in _drop_redundant(matrix, np.array(stations, dtype=np.int64), keep,
                                            goals, connected)]
