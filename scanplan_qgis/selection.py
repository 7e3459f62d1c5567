"""Station selection: fewest stations reaching the coverage target (paper 2.5).

Greedy picks the station that sees the most still-unseen target cells until the target is
met; backtracking then drops every station the others make redundant, least useful first.
The exact selector then solves the same problem as an integer programme (HiGHS through
``scipy.optimize.milp``): the true minimum, or the best bound when time runs out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse

from .config import PlanConfig
from .errors import ScanPlanError


@dataclass
class Selection:
    stations: np.ndarray  # observer indices, in greedy order (most useful first)
    covered: np.ndarray  # bool per target cell: seen by at least one station
    coverable: np.ndarray  # bool per target cell: seen by at least one candidate
    basis: int  # number of target cells the coverage is a fraction of
    greedy_count: int  # stations after greedy, before backtracking
    goal: int  # target cells that must be covered
    method: str = "greedy"  # which selector chose the stations
    backtracked_count: int | None = None  # greedy + backtracking
    exact_count: int | None = None  # the integer programme's best solution
    lower_bound: float | None = None  # proven lower bound on the number of stations
    exact_status: str = "not run"
    exact_time_s: float = 0.0
    goals: list = field(default_factory=list)  # (name, cells to cover, basis) per goal
    # (name, cell mask, cells to cover, basis) per goal: what other models build on
    goal_masks: list = field(default_factory=list, repr=False)

    @property
    def gap(self) -> float | None:
        """Stations above the proven lower bound, as a fraction of the plan's count."""
        if self.lower_bound is None:
            return None
        return max(0.0, (len(self.stations) - math.ceil(self.lower_bound - 1e-6))
                   / max(1, len(self.stations)))

    @property
    def coverage(self) -> float:
        return float(self.covered[self.coverable].sum() / max(1, self.coverable.sum()))


def select(matrix: sparse.csr_matrix, config: PlanConfig,
           forced: np.ndarray | None = None, eligible: np.ndarray | None = None,
           target_class: np.ndarray | None = None) -> Selection:
    """Choose stations among the rows of ``matrix`` (observers x target cells).

    ``forced`` rows are always stations (door stations); ``eligible`` masks the rows that
    may be chosen (the rest only count through ``forced``). With per-class coverage targets
    (``config.coverage_by_class``), ``target_class`` gives each cell's class code and every
    class must reach its own target at once.
    """
    matrix = sparse.csr_matrix(matrix, dtype=bool)
    n_obs, n_t = matrix.shape
    forced = np.zeros(0, dtype=np.int64) if forced is None else np.asarray(forced, np.int64)
    if eligible is None:
        eligible = np.ones(n_obs, dtype=bool)
    usable = eligible.copy()
    usable[forced] = True
    coverable = np.asarray(matrix[usable].sum(axis=0)).ravel() > 0
    n_coverable = int(coverable.sum())
    basis = n_coverable if config.coverage_of == "coverable" else n_t
    if basis == 0:
        raise ScanPlanError("no target cell is visible from any candidate within --range "
                            f"{config.max_range} m; raise --range or check the target layers")
    goals = _goals(config, coverable, target_class, n_t)
    goal = sum(g for _, _, g, _ in goals)
    csc = matrix.tocsc()
    covered = np.zeros(n_t, dtype=bool)
    chosen: list[int] = []
    gains = np.diff(matrix.indptr).astype(np.int64)

    def take(i: int) -> None:
        cells = matrix.indices[matrix.indptr[i]:matrix.indptr[i + 1]]
        new = cells[~covered[cells]]
        covered[new] = True
        chosen.append(i)
        if len(new):
            rows = np.concatenate([csc.indices[csc.indptr[t]:csc.indptr[t + 1]] for t in new])
            gains[:] -= np.bincount(rows, minlength=n_obs)

    for i in forced:
        if i not in chosen:
            take(int(i))
    masked = np.where(eligible, 0, -1)
    limit = config.max_stations
    while not _met(covered, goals):
        if len(goals) == 1:
            score = np.where(masked < 0, -1, gains).astype(float)
        else:  # weighted greedy: new cells of each class, up to its need, over its goal
            score = np.zeros(n_obs)
            for _, mask, g, _ in goals:
                need = g - int((covered & mask).sum())
                if need > 0:
                    gain = np.asarray(matrix[:, mask & ~covered].sum(axis=1)).ravel()
                    score += np.minimum(gain, need) / g
            score[masked < 0] = -1
        score[chosen] = -1
        best = int(np.argmax(score))
        if score[best] <= 0:
            break
        if limit is not None and len(chosen) >= limit:
            reached = ", ".join(f"{name} {(covered & mask).sum() / max(1, b):.4f}"
                                for name, mask, _, b in goals)
            raise ScanPlanError(
                f"--max-stations {limit}: not enough for the coverage target; {limit} "
                f"stations reach {reached}; raise --max-stations or lower --coverage")
        take(best)
    greedy_count = len(chosen)

    stations = _drop_redundant(matrix, np.array(chosen, dtype=np.int64), set(forced.tolist()),
                               goals)
    covered = np.asarray(matrix[stations].sum(axis=0)).ravel() > 0
    sel = Selection(stations=stations, covered=covered, coverable=coverable, basis=basis,
                    greedy_count=greedy_count, goal=goal, backtracked_count=len(stations),
                    goals=[(name, g, b) for name, _, g, b in goals], goal_masks=goals)
    if config.selector == "greedy" or too_large_for_auto(matrix, eligible, config):
        if config.selector == "auto":
            sel.exact_status = "skipped: too large for --selector auto (use exact)"
        return sel
    if config.column_views or config.min_overlap is not None:
        # the integer programme with those requirements (exact_requirements) does it all
        sel.exact_status = "with the column and overlap requirements"
        return sel
    return _exact(matrix, sel, forced, eligible, exact_time_limit(config), goals)


def too_large_for_auto(matrix: sparse.csr_matrix, eligible: np.ndarray,
                       config: PlanConfig) -> bool:
    return config.selector == "auto" and (matrix.nnz > AUTO_MAX_NNZ
                                          or int(eligible.sum()) > AUTO_MAX_CANDIDATES)


def exact_time_limit(config: PlanConfig) -> float:
    """The exact selector's time limit: ``--time-limit``, at most 15 s under auto."""
    return config.selector_time_limit if config.selector == "exact" else min(
        config.selector_time_limit, AUTO_TIME_LIMIT)


def _goals(config: PlanConfig, coverable: np.ndarray, target_class, n_t: int):
    """[(name, cell mask, cells to cover, basis)]: one overall goal, or one per class."""
    def basis_of(mask):
        return int((coverable & mask).sum()) if config.coverage_of == "coverable" \
            else int(mask.sum())

    if not config.coverage_by_class or target_class is None:
        mask = np.ones(n_t, dtype=bool)
        b = basis_of(mask)
        goals = [("all", mask, int(math.ceil(config.coverage * b - 1e-9)), b)]
    else:
        from .classes import CLASS_CODES

        per = dict(config.coverage_by_class)
        goals = []
        for c in config.targets:
            mask = target_class == CLASS_CODES[c]
            b = basis_of(mask)
            if b:
                goals.append((c, mask, int(math.ceil(per.get(c, config.coverage) * b - 1e-9)),
                              b))
    per = dict(config.coverage_by_class)
    for name, mask, g, b in goals:
        reach = int((coverable & mask).sum())
        if g > reach:
            what = f"--coverage {config.coverage}" if name == "all" else \
                f"--coverage {name}={per.get(name, config.coverage)}"
            raise ScanPlanError(
                f"{what}: cannot be reached; at most {reach / max(1, b):.4f} of the "
                f"{'' if name == 'all' else name + ' '}target cells are visible from any "
                "candidate; lower --coverage or use --coverage-of coverable")
    return goals


def _met(covered: np.ndarray, goals) -> bool:
    return all(int((covered & mask).sum()) >= g for _, mask, g, _ in goals)


#: ``--selector auto`` runs the integer programme up to this size (it proves the sample's
#: optimum in about 2.5 s; a 4,000-candidate floor can take minutes)
AUTO_MAX_NNZ = 3_000_000
AUTO_TIME_LIMIT = 15.0  # s: auto proves small optima and bounds the rest, it does not wait
AUTO_MAX_CANDIDATES = 2_500
LP_SHARE = 0.3  # of the exact selector's time, at most, for the LP relaxation's bound


def weighted_cells(matrix: sparse.csr_matrix, cells: np.ndarray | None = None):
    """Collapse target cells seen by exactly the same candidates into one weighted cell.

    Returns (groups x candidates incidence, weights); cells seen by none are dropped."""
    cols = matrix.tocsc()
    if cells is None:
        cells = np.arange(matrix.shape[1])
    keys: dict[bytes, int] = {}
    weights: list[int] = []
    rows, members = [], []
    for t in cells:
        idx = cols.indices[cols.indptr[t]:cols.indptr[t + 1]]
        if not len(idx):
            continue
        k = np.sort(idx).tobytes()
        g = keys.get(k)
        if g is None:
            g = keys[k] = len(weights)
            weights.append(0)
            rows.append(np.full(len(idx), g))
            members.append(idx)
        weights[g] += 1
    if not weights:
        return sparse.csr_matrix((0, matrix.shape[0])), np.zeros(0)
    inc = sparse.csr_matrix((np.ones(sum(len(r) for r in rows)),
                             (np.concatenate(rows), np.concatenate(members))),
                            shape=(len(weights), matrix.shape[0]))
    return inc, np.array(weights, dtype=float)


@dataclass
class CoverageModel:
    """The covering programme over x (one binary per candidate) and y (one per weighted
    cell): min sum x  s.t.  y_g <= sum_{c sees g} x_c,  sum_{g in goal k} w_g y_g >= goal_k,
    0 <= y <= 1 (y is integral at the optimum). Other models add columns and rows to it."""

    n: int  # candidates (the first n variables)
    lo: np.ndarray
    hi: np.ndarray
    rows: sparse.csr_matrix  # constraint rows over all variables
    row_lo: np.ndarray
    row_hi: np.ndarray

    @property
    def n_vars(self) -> int:
        return len(self.lo)

    def cost(self) -> np.ndarray:
        return np.concatenate([np.ones(self.n), np.zeros(self.n_vars - self.n)])

    def integrality(self) -> np.ndarray:
        return self.cost()


def coverage_model(matrix: sparse.csr_matrix, goals, forced: np.ndarray,
                   eligible: np.ndarray, drop_dominated: bool = True) -> CoverageModel:
    """The covering programme of ``goals``; ``drop_dominated`` fixes to 0 the candidates
    another sees more than (valid for coverage alone, not with other requirements)."""
    n = matrix.shape[0]
    blocks = [weighted_cells(matrix, np.flatnonzero(mask)) for _, mask, _, _ in goals]
    inc = sparse.vstack([b[0] for b in blocks]).tocsr()
    w = np.concatenate([b[1] for b in blocks])
    g = len(w)
    lo = np.zeros(n + g)
    hi = np.ones(n + g)
    hi[:n][~eligible] = 0
    if drop_dominated:
        hi[:n][_dominated(inc, eligible)] = 0  # never needed: another sees all it sees
    lo[forced] = 1
    hi[forced] = 1
    link = sparse.hstack([-inc, sparse.identity(g)]).tocsr()
    cover = []
    start = 0
    for b in blocks:  # one covering row per goal, over its own weighted cells
        wk = np.zeros(n + g)
        wk[n + start:n + start + len(b[1])] = b[1]
        cover.append(wk)
        start += len(b[1])
    need = np.array([gk for _, _, gk, _ in goals], dtype=float)
    return CoverageModel(n=n, lo=lo, hi=hi,
                         rows=sparse.vstack([link, sparse.csr_matrix(np.array(cover))]).tocsr(),
                         row_lo=np.concatenate([np.full(g, -np.inf), need]),
                         row_hi=np.concatenate([np.zeros(g), np.full(len(need), np.inf)]))


def _exact(matrix: sparse.csr_matrix, greedy: Selection, forced: np.ndarray,
           eligible: np.ndarray, time_limit: float, goals) -> Selection:
    """Minimum stations meeting every goal, by integer programming (``CoverageModel``)."""
    import time

    from scipy.optimize import Bounds, LinearConstraint

    from . import solver

    t0 = time.perf_counter()
    model = coverage_model(matrix, goals, forced, eligible)
    n = model.n
    cost = model.cost()
    upper = len(greedy.stations)
    # The LP relaxation first, on a share of the time: a bound that holds whatever the
    # search does later (HiGHS may be stopped before its own root LP is solved), and
    # when it rounds up to greedy's count it proves greedy's plan optimal by itself.
    lp = solver.solve(cost, bounds=Bounds(model.lo, model.hi),
                      constraints=[LinearConstraint(model.rows, model.row_lo, model.row_hi)],
                      time_limit=max(0.5, LP_SHARE * time_limit))
    bound = float(lp.fun) if lp.status == 0 else None
    from_lp = bound is not None
    if bound is not None and math.ceil(bound - 1e-6) >= upper:
        out = greedy
        out.exact_count, out.lower_bound = upper, float(upper)
        out.exact_status = "optimal (greedy's plan: the LP bound rounds up to it)"
        out.exact_time_s = time.perf_counter() - t0
        return out
    res = solver.solve(cost, integrality=model.integrality(),
                       bounds=Bounds(model.lo, model.hi),
                       constraints=[LinearConstraint(model.rows, model.row_lo, model.row_hi),
                                    # only a plan better than greedy's is worth finding;
                                    # none at all proves greedy's optimal
                                    LinearConstraint(cost[None, :], 0, upper - 1)],
                       time_limit=max(1.0, time_limit - (time.perf_counter() - t0)))
    elapsed = time.perf_counter() - t0
    status = {0: "optimal", 1: "time limit"}.get(res.status, f"failed: {res.message}")
    dual = getattr(res, "mip_dual_bound", None)
    if dual is not None and np.isfinite(dual) and (bound is None or dual > bound):
        bound, from_lp = float(dual), False
    if res.status == 2:  # infeasible: no plan with fewer stations exists
        status, bound = "optimal (greedy's plan: none with fewer stations exists)", \
            float(upper)
        from_lp = False
    if from_lp and res.status != 0:
        status += "; bound from the LP relaxation"
    out, exact_count = greedy, None
    if res.x is not None:
        chosen = np.flatnonzero(res.x[:n] > 0.5)
        covered = np.asarray(matrix[chosen].sum(axis=0)).ravel() > 0
        exact_count = int(len(chosen))
        if res.status == 0:
            bound = float(exact_count)
        # the exact plan replaces greedy's only when it needs fewer stations: at equal
        # counts greedy's plan sees more (it takes the biggest gains first)
        if _met(covered, goals) and exact_count < len(greedy.stations):
            out = Selection(stations=_greedy_order(matrix, chosen, forced), covered=covered,
                            coverable=greedy.coverable, basis=greedy.basis,
                            greedy_count=greedy.greedy_count, goal=greedy.goal,
                            method="exact", goals=greedy.goals,
                            goal_masks=greedy.goal_masks)
    out.backtracked_count = greedy.backtracked_count
    out.exact_count = exact_count
    out.lower_bound = bound
    out.exact_status = status
    out.exact_time_s = elapsed
    return out


def _dominated(inc: sparse.csr_matrix, eligible: np.ndarray) -> np.ndarray:
    """Candidates whose seen cells are a subset of another eligible candidate's (ties
    broken by index): an optimum never needs them, and dropping them shrinks the model."""
    inc = inc.tocsc().astype(np.int32)
    inter = (inc.T @ inc).tocoo()
    size = np.asarray(inc.sum(axis=0)).ravel()
    i, j, c = inter.row, inter.col, inter.data
    sub = (i != j) & (c == size[i]) & eligible[j] & (
        (size[j] > size[i]) | ((size[j] == size[i]) & (j < i)))
    out = np.zeros(inc.shape[1], dtype=bool)
    out[i[sub]] = True
    return out & eligible


def _greedy_order(matrix, chosen: np.ndarray, forced: np.ndarray) -> np.ndarray:
    """Order chosen stations as greedy would pick them: forced ones first, then by the
    most new target cells (ranks become scan ids)."""
    matrix = matrix.tocsr()
    covered = np.zeros(matrix.shape[1], dtype=bool)
    rest = [int(c) for c in chosen if c not in set(forced.tolist())]
    order = [int(c) for c in chosen if c in set(forced.tolist())]
    for c in order:
        covered[matrix.indices[matrix.indptr[c]:matrix.indptr[c + 1]]] = True
    while rest:
        gains = [int((~covered[matrix.indices[matrix.indptr[c]:matrix.indptr[c + 1]]]).sum())
                 for c in rest]
        k = int(np.argmax(gains))
        c = rest.pop(k)
        covered[matrix.indices[matrix.indptr[c]:matrix.indptr[c + 1]]] = True
        order.append(c)
    return np.array(order, dtype=np.int64)


def fixed_selection(matrix: sparse.csr_matrix, config: PlanConfig,
                    coverable: np.ndarray) -> Selection:
    """Every observer is a station (a user's own stations): coverage only, no choice.
    ``coverable`` says which target cells some candidate of the regular grid sees."""
    matrix = sparse.csr_matrix(matrix, dtype=bool)
    n_obs, n_t = matrix.shape
    covered = np.asarray(matrix.sum(axis=0)).ravel() > 0
    coverable = coverable | covered
    basis = int(coverable.sum()) if config.coverage_of == "coverable" else n_t
    return Selection(stations=np.arange(n_obs, dtype=np.int64), covered=covered,
                     coverable=coverable, basis=max(basis, 1), greedy_count=n_obs,
                     goal=int(math.ceil(config.coverage * basis - 1e-9)))


def _drop_redundant(matrix, stations: np.ndarray, keep: set[int], goals,
                    allowed=None) -> np.ndarray:
    """Backtracking: remove stations whose loss keeps every goal, least unique first;
    ``allowed(rest)`` may veto a removal (the stations that would be left)."""
    stations = list(stations)
    changed = True
    while changed:
        changed = False
        counts = np.asarray(matrix[stations].sum(axis=0)).ravel()
        unique = []
        for i in stations:
            cells = matrix.indices[matrix.indptr[i]:matrix.indptr[i + 1]]
            unique.append(int((counts[cells] == 1).sum()))
        for _, i in sorted(zip(unique, stations, strict=True), key=lambda t: (t[0], -t[1])):
            if i in keep:
                continue
            cells = matrix.indices[matrix.indptr[i]:matrix.indptr[i + 1]]
            after = counts > 0
            after[cells[counts[cells] == 1]] = False
            if _met(after, goals) and (allowed is None or allowed(
                    np.array([s for s in stations if s != i], dtype=np.int64))):
                stations.remove(i)
                changed = True
                break
    return np.array(stations, dtype=np.int64)


def coverage_curve(matrix: sparse.csr_matrix, order: np.ndarray, basis: int) -> np.ndarray:
    """Cumulative covered fraction after each station of ``order``."""
    matrix = sparse.csr_matrix(matrix, dtype=bool)
    covered = np.zeros(matrix.shape[1], dtype=bool)
    out = []
    for i in order:
        covered[matrix.indices[matrix.indptr[i]:matrix.indptr[i + 1]]] = True
        out.append(covered.sum() / max(1, basis))
    return np.array(out)
