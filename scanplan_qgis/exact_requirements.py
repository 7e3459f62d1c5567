"""The fewest stations for coverage, columns from two sides and registration together.

The covering programme of ``selection.CoverageModel`` gains:

- columns (``--column-views``): for every column k and every candidate a that sees it, a
  variable u_ka <= x_a and u_ka <= sum of x_b over the candidates b that see k at least 90
  degrees away from a; sum_a u_ka >= 1. Then two chosen stations see k from two sides.
- registration (``--min-overlap``): the chosen stations' overlap graph must be connected.
  Every chosen station needs a chosen neighbour (valid once no single station suffices),
  and connectivity is enforced by vertex-separator cuts added lazily, as in the
  connectivity-constrained scan planning of ISPRS J. 2021 (doi 10.1016/j.isprsjprs.2021.07.013):
  when the solution falls apart into components, for a in one component S, b in another and
  C a set of unchosen candidates separating them in the candidates' overlap graph,
  x_a + x_b - 1 <= sum_{c in C} x_c. The programme is solved again until an optimal plan
  is connected or the time runs out (every solve is a relaxation of the full programme,
  so its bound holds).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.optimize import Bounds, LinearConstraint
from scipy.sparse import csgraph

from . import solver
from .requirements import _apart, connect_on, seen_from_two_sides
from .selection import _dominated, _met, coverage_model

#: at most this many separator cuts per round (pairs of components)
MAX_CUTS_PER_ROUND = 200


@dataclass
class JointResult:
    stations: np.ndarray | None  # the best plan with fewer stations than the upper bound
    proven: bool  # the plan (or, without one, the upper bound's plan) is optimal
    lower_bound: float | None
    status: str
    rounds: int  # programmes solved (separator rounds)
    time_s: float


def solve(matrix: sparse.csr_matrix, goals, forced: np.ndarray, eligible: np.ndarray,
          seers: dict[str, tuple] | None, graph: sparse.csr_matrix | None, upper: int,
          time_limit: float) -> JointResult:
    """Look for a plan with fewer than ``upper`` stations meeting ``goals`` (selection's),
    every column of ``seers`` (requirements.column_seers, only those that can be met) and,
    when ``graph`` (candidates x candidates overlap, symmetric) is given, connectivity.

    Finding none proves the upper bound's plan optimal."""
    t0 = time.perf_counter()
    matrix = sparse.csr_matrix(matrix, dtype=bool)
    n = matrix.shape[0]
    usable = eligible.copy()
    usable[forced] = True
    if graph is not None and _one_station_suffices(matrix, goals, forced, usable, seers):
        graph = None  # one station is connected by itself: coverage and columns decide
    model = coverage_model(matrix, goals, forced, eligible, drop_dominated=False)
    # A candidate whose cells another's include is never needed for coverage, and the
    # other overlaps every station at least as much, so it never helps registration
    # either; only its bearing to a column is its own.
    dominated = _dominated(matrix.T, eligible)
    if seers:
        for rows_k, _ in seers.values():
            dominated[rows_k] = False
    model.hi[:n][dominated] = 0
    lo, hi = list(model.lo), list(model.hi)
    rows = [model.rows]
    row_lo, row_hi = [model.row_lo], [model.row_hi]
    n_vars = model.n_vars

    def add_rows(entries: list[tuple[list[int], list[float]]], rlo: float, rhi: float):
        data, ri, ci = [], [], []
        for k, (cols, vals) in enumerate(entries):
            ri += [k] * len(cols)
            ci += list(cols)
            data += list(vals)
        rows.append(sparse.csr_matrix((data, (ri, ci)), shape=(len(entries), n_vars)))
        row_lo.append(np.full(len(entries), rlo))
        row_hi.append(np.full(len(entries), rhi))

    if seers:  # u variables: one per column and candidate seeing it
        col_rows, u_rows, sum_rows = [], [], []
        for rows_k, ang in seers.values():
            keep = usable[rows_k]
            rows_k, ang = rows_k[keep], ang[keep]
            us = []
            for a, ang_a in zip(rows_k, ang, strict=True):
                partners = rows_k[_apart(ang_a, ang)]
                if not len(partners):
                    continue
                u = n_vars + len(col_rows)
                us.append(u)
                col_rows.append((int(a), [int(b) for b in partners], u))
            sum_rows.append(us)
        n_vars += len(col_rows)
        lo += [0.0] * len(col_rows)
        hi += [1.0] * len(col_rows)
        rows[0] = sparse.hstack([rows[0], sparse.csr_matrix((rows[0].shape[0],
                                                              len(col_rows)))]).tocsr()
        for a, partners, u in col_rows:
            u_rows.append(([u, a], [1.0, -1.0]))
            u_rows.append(([u] + partners, [1.0] + [-1.0] * len(partners)))
        add_rows(u_rows, -np.inf, 0.0)
        add_rows([(us, [1.0] * len(us)) for us in sum_rows], 1.0, np.inf)
    cost = np.zeros(n_vars)
    cost[:n] = 1
    integrality = cost.copy()
    add_rows([(list(range(n)), [1.0] * n)], 0.0, upper - 1)  # better than the upper bound
    count_row = len(row_hi) - 1
    if graph is not None:
        keep = sparse.diags(usable.astype(float))
        graph = (keep @ sparse.csr_matrix(graph, dtype=float) @ keep).tocsr()
        graph.eliminate_zeros()
        deg = []
        for a in np.flatnonzero(usable):  # a chosen station needs a chosen neighbour
            nb = graph.indices[graph.indptr[a]:graph.indptr[a + 1]]
            deg.append(([int(a)] + [int(b) for b in nb], [1.0] + [-1.0] * len(nb)))
        add_rows(deg, -np.inf, 0.0)

    # Rounds: every integer plan a round returns either joins the scans (the best plan so
    # far: later rounds look for one with fewer stations) or falls apart (its separator
    # cuts hold for every plan, so they stay). A round that stops at its own time limit
    # still gives one or the other, so rounds start short and grow only when one finds
    # nothing. Every round's bound holds below its count limit: min(bound, upper) is a
    # lower bound on the optimum.
    rounds, bound, status, best = 0, None, "time limit", None
    step = time_limit if graph is None else max(1.0, time_limit / 8)
    while True:
        left = time_limit - (time.perf_counter() - t0)
        if left <= 0.05:
            break
        rounds += 1
        res = solver.solve(cost, integrality=integrality,
                           bounds=Bounds(np.array(lo), np.array(hi)),
                           constraints=[LinearConstraint(sparse.vstack(rows).tocsr(),
                                                         np.concatenate(row_lo),
                                                         np.concatenate(row_hi))],
                           time_limit=min(step, left))
        dual = getattr(res, "mip_dual_bound", None)
        if res.status == 2:  # no plan with fewer stations: the best so far is optimal
            bound, status = float(upper), "optimal"
            break
        if dual is not None and np.isfinite(dual):
            bound = max(bound or 0.0, min(float(dual), float(upper)))
        if res.x is None:
            if res.status != 1:
                status = f"failed: {res.message}"
                break
            step *= 2  # nothing found in time: give the next round longer
            continue
        chosen = np.flatnonzero(res.x[:n] > 0.5)
        cuts = [] if graph is None else _separator_cuts(graph, chosen)
        if cuts:
            add_rows(cuts, -np.inf, 1.0)
            # the plan, joined by the fewest connecting stations, may still beat the best
            added, joined = connect_on(graph, chosen)
            if joined and len(chosen) + len(added) < upper:
                best = np.concatenate([chosen, np.array(added, dtype=np.int64)])
                upper = len(best)
                row_hi[count_row][0] = upper - 1
            continue
        ok = _met(np.asarray(matrix[chosen].sum(axis=0)).ravel() > 0, goals) and (
            not seers or len(seen_from_two_sides(seers, chosen)) == len(seers))
        if not ok:  # numerical trouble: trust nothing from this solve
            status = "failed: the programme's plan misses a requirement"
            break
        best, upper = chosen, len(chosen)
        if res.status == 0:  # optimal below the old count limit, and it joins the scans
            bound, status = float(upper), "optimal"
            break
        row_hi[count_row][0] = upper - 1
        step *= 2  # no new cut: what is left is the proof, which wants time
    if status == "optimal" and best is None:
        status = "optimal (the greedy plan: none with fewer stations exists)"
    return JointResult(best, status.startswith("optimal"), bound, status, rounds,
                       time.perf_counter() - t0)


def _one_station_suffices(matrix, goals, forced, usable, seers) -> bool:
    """A single station can meet everything (then connectivity asks nothing)."""
    if seers or len(forced) > 1:
        return False  # a column from two sides needs two stations
    rows = forced if len(forced) else np.flatnonzero(usable)
    ok = np.ones(len(rows), dtype=bool)
    for _, mask, need, _ in goals:  # the cells of each goal every candidate sees alone
        ok &= np.asarray(matrix[rows][:, mask].sum(axis=1)).ravel() >= need
    return bool(ok.any())


def _separator_cuts(graph: sparse.csr_matrix,
                    chosen: np.ndarray) -> list[tuple[list[int], list[float]]]:
    """x_a + x_b - x(C) <= 1 for a, b in different components of the
    chosen stations' overlap graph, C = the neighbours of b's part of the graph left
    when a's component and its neighbours are taken out (unchosen, and it separates).
    ``graph`` holds only the usable candidates' edges."""
    sub = graph[chosen][:, chosen]
    n_comp, comp = csgraph.connected_components(sub, directed=False)
    if n_comp <= 1:
        return []
    n = graph.shape[0]
    g = graph
    live = np.diff(g.indptr) > 0
    live[chosen] = True
    members = [chosen[comp == k] for k in range(n_comp)]
    cuts = []
    for i in range(n_comp):
        s_mask = np.zeros(n, dtype=bool)
        s_mask[chosen[comp == i]] = True
        ns = _neighbours(g, s_mask)
        rest = ~(s_mask | ns) & live
        idx = np.flatnonzero(rest)
        _, part = csgraph.connected_components(g[idx][:, idx], directed=False)
        where = np.full(n, -1)
        where[idx] = part
        for j in range(n_comp):
            if j == i:
                continue
            # S_j is connected and outside S_i and its neighbours: one part, one separator
            t_mask = where == where[members[j][0]]
            sep = np.flatnonzero(_neighbours(g, t_mask) & ns).tolist()
            for a in members[i]:
                for b in members[j]:
                    if a < b:  # (b, a) gets the cut from j's side
                        cuts.append(([int(a), int(b)] + sep, [1.0, 1.0] + [-1.0] * len(sep)))
                    if len(cuts) >= MAX_CUTS_PER_ROUND:
                        return cuts
    return cuts


def _neighbours(g: sparse.csr_matrix, mask: np.ndarray) -> np.ndarray:
    """Nodes adjacent to ``mask``'s, outside it."""
    rows = np.flatnonzero(mask)
    if not len(rows):
        return np.zeros(g.shape[0], dtype=bool)
    return (np.asarray(g[rows].sum(axis=0)).ravel() > 0) & ~mask
