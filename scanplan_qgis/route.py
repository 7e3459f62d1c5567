"""Open travelling-salesman route: ant colony system, then 2-opt (paper 2.6), polished by
iterated local search (``local_search``), checked against Held-Karp (exact, up to 16
points) or its 1-tree lower bound. Past ACS_MAX stops the ants are left out.

The open route (every station once, no return) is solved as a closed tour with a dummy
node at zero distance from every station; cutting the tour at the dummy leaves the best
open path. A fixed start is forced next to the dummy by making every other dummy edge
cost the same large constant, which every tour pays exactly once.

ACS follows Dorigo & Gambardella (1997): pseudo-random proportional rule (q0), local
pheromone update on every move, global update on the best tour so far; each ant's tour is
improved by 2-opt. The ants run in one thread from a fixed seed, so a seed gives one route.
"""

from __future__ import annotations

from dataclasses import dataclass

# isort: off
from . import _numba  # noqa: F401  (sets NUMBA_CACHE_DIR before numba loads)

import numba  # noqa: E402
import numpy as np  # noqa: E402

from . import local_search  # noqa: E402
# isort: on

BETA = 2.0
Q0 = 0.9
RHO = 0.1  # local evaporation
ALPHA = 0.1  # global evaporation


@dataclass
class Tour:
    order: np.ndarray  # indices into the distance matrix, in visiting order
    length: float  # sum of the matrix distances along the order
    # aco (ant colony + 2-opt), +ils (then iterated local search), ils (nearest neighbour
    # + 2-opt, then iterated local search: big instances) or held-karp (exact)
    method: str = "aco"
    optimum: float | None = None  # the exact optimum, when Held-Karp ran
    bound: float | None = None  # a proven lower bound otherwise

    @property
    def gap(self) -> float | None:
        """How far the route may be above the optimum, as a fraction."""
        ref = self.optimum if self.optimum is not None else self.bound
        if ref is None or self.length <= 0:
            return None
        return max(0.0, (self.length - ref) / self.length)


_tour_length = local_search.tour_length


@numba.njit(cache=True)
def _two_opt(d, tour):
    """First-improvement 2-opt on a closed symmetric tour, in place."""
    n = len(tour)
    improved = True
    while improved:
        improved = False
        for i in range(n - 1):
            a, b = tour[i], tour[i + 1]
            for j in range(i + 2, n if i > 0 else n - 1):
                c, e = tour[j], tour[(j + 1) % n]
                delta = d[a, c] + d[b, e] - d[a, b] - d[c, e]
                if delta < -1e-10:
                    lo, hi = i + 1, j
                    while lo < hi:
                        tour[lo], tour[hi] = tour[hi], tour[lo]
                        lo += 1
                        hi -= 1
                    a, b = tour[i], tour[i + 1]
                    improved = True
    return tour


@numba.njit(cache=True)
def _nearest_neighbour(d, start):
    n = d.shape[0]
    seen = np.zeros(n, dtype=np.bool_)
    tour = np.empty(n, dtype=np.int64)
    tour[0] = start
    seen[start] = True
    for k in range(1, n):
        cur = tour[k - 1]
        best, bd = -1, np.inf
        for j in range(n):
            if not seen[j] and d[cur, j] < bd:
                best, bd = j, d[cur, j]
        tour[k] = best
        seen[best] = True
    return tour


@numba.njit(cache=True)
def _acs(d, n_ants, n_iter, seed):
    np.random.seed(seed)
    n = d.shape[0]
    eta = np.empty((n, n))
    for i in range(n):
        for j in range(n):
            eta[i, j] = (1.0 / (d[i, j] + 1e-9)) ** BETA
    best = _two_opt(d, _nearest_neighbour(d, 0))
    best_len = _tour_length(d, best)
    tau0 = 1.0 / (n * max(best_len, 1e-9))
    tau = np.full((n, n), tau0)
    tour = np.empty(n, dtype=np.int64)
    seen = np.zeros(n, dtype=np.bool_)
    w = np.empty(n)
    for _ in range(n_iter):
        for _a in range(n_ants):
            seen[:] = False
            cur = np.random.randint(n)
            tour[0] = cur
            seen[cur] = True
            for k in range(1, n):
                total = 0.0
                arg, argv = -1, -1.0
                for j in range(n):
                    if seen[j]:
                        w[j] = 0.0
                    else:
                        w[j] = tau[cur, j] * eta[cur, j]
                        total += w[j]
                        if w[j] > argv:
                            arg, argv = j, w[j]
                if np.random.random() < Q0 or total <= 0:
                    nxt = arg
                else:
                    r = np.random.random() * total
                    nxt = -1
                    for j in range(n):
                        if not seen[j]:
                            r -= w[j]
                            nxt = j
                            if r <= 0:
                                break
                tau[cur, nxt] = (1 - RHO) * tau[cur, nxt] + RHO * tau0
                tau[nxt, cur] = tau[cur, nxt]
                tour[k] = nxt
                seen[nxt] = True
                cur = nxt
            tau[cur, tour[0]] = (1 - RHO) * tau[cur, tour[0]] + RHO * tau0
            tau[tour[0], cur] = tau[cur, tour[0]]
            _two_opt(d, tour)
            length = _tour_length(d, tour)
            if length < best_len - 1e-12:
                best_len = length
                best[:] = tour
        for k in range(n):
            i, j = best[k], best[(k + 1) % n]
            tau[i, j] = (1 - ALPHA) * tau[i, j] + ALPHA / max(best_len, 1e-9)
            tau[j, i] = tau[i, j]
    return best


def open_route(dist: np.ndarray, start: int | None = None, seed: int = 0, ants: int = 10,
               iterations: int = 200) -> Tour:
    """Shortest open path through every point of ``dist`` (symmetric, finite), optionally
    from a fixed ``start``."""
    dist = np.asarray(dist, dtype=np.float64)
    n = dist.shape[0]
    if n == 1:
        return Tour(order=np.zeros(1, dtype=np.int64), length=0.0)
    big = 1.0 + 2.0 * float(dist.sum())
    d = np.zeros((n + 1, n + 1))
    d[1:, 1:] = dist
    if start is not None:
        d[0, 1:] = d[1:, 0] = big
        d[0, start + 1] = d[start + 1, 0] = 0.0
    method = "aco"
    if n <= ACS_MAX:
        tour = _acs(d, ants, iterations, seed)
    else:  # ants cost O(n²) a tour: past a few hundred stops local search does better
        tour, method = _two_opt(d, _nearest_neighbour(d, 0)), "ils"
    if n >= ILS_MIN:
        before = _tour_length(d, tour)
        tour = local_search.improve(d, tour, seed=seed)
        if method == "aco" and _tour_length(d, tour) < before - 1e-9:
            method = "aco+ils"
    k = int(np.flatnonzero(tour == 0)[0])
    path = np.concatenate([tour[k + 1:], tour[:k]]) - 1
    if start is not None and path[0] != start:
        path = path[::-1]
    length = float(sum(dist[a, b] for a, b in zip(path[:-1], path[1:], strict=True)))
    return Tour(order=path.astype(np.int64), length=length, method=method)


#: the ant colony builds routes up to this many stops; beyond, nearest neighbour + 2-opt
#: starts the iterated local search
ACS_MAX = 250
#: from this many stops on, iterated local search polishes the route
ILS_MIN = 8


#: open routes of up to this many points are solved exactly by Held-Karp
HELD_KARP_MAX = 16


@numba.njit(cache=True)
def _held_karp(d, start):
    """Exact shortest open path through all points (Held-Karp dynamic programme over
    subsets), optionally from ``start`` (-1: any start). O(2^n n^2)."""
    n = d.shape[0]
    full = 1 << n
    cost = np.full((full, n), np.inf)
    prev = np.full((full, n), -1, dtype=np.int64)
    for i in range(n):
        if start < 0 or i == start:
            cost[1 << i, i] = 0.0
    for mask in range(1, full):
        for last in range(n):
            c = cost[mask, last]
            if c == np.inf or not (mask >> last) & 1:
                continue
            for nxt in range(n):
                if (mask >> nxt) & 1:
                    continue
                m2 = mask | (1 << nxt)
                v = c + d[last, nxt]
                if v < cost[m2, nxt]:
                    cost[m2, nxt] = v
                    prev[m2, nxt] = last
    best, end = np.inf, -1
    for i in range(n):
        if cost[full - 1, i] < best:
            best, end = cost[full - 1, i], i
    order = np.empty(n, dtype=np.int64)
    mask = full - 1
    for k in range(n - 1, -1, -1):
        order[k] = end
        p = prev[mask, end]
        mask ^= 1 << end
        end = p
    return order, best


def held_karp(dist: np.ndarray, start: int | None = None) -> Tour:
    """The exact shortest open route (up to HELD_KARP_MAX points)."""
    dist = np.asarray(dist, dtype=np.float64)
    if dist.shape[0] > HELD_KARP_MAX:
        raise ValueError(f"Held-Karp takes at most {HELD_KARP_MAX} points")
    order, length = _held_karp(dist, -1 if start is None else int(start))
    return Tour(order=order, length=float(length))


@numba.njit(cache=True)
def _one_tree(d, pi):
    """Minimum 1-tree of the penalised matrix d + pi_i + pi_j: a spanning tree of nodes
    1..n-1 plus node 0's two cheapest edges. Returns its cost and the node degrees."""
    n = d.shape[0]
    in_tree = np.zeros(n, dtype=np.bool_)
    best = np.full(n, np.inf)
    parent = np.full(n, -1, dtype=np.int64)
    deg = np.zeros(n, dtype=np.int64)
    total = 0.0
    best[1] = 0.0
    for _ in range(n - 1):
        u, bu = -1, np.inf
        for v in range(1, n):
            if not in_tree[v] and best[v] < bu:
                u, bu = v, best[v]
        in_tree[u] = True
        total += bu
        if parent[u] >= 0:
            deg[u] += 1
            deg[parent[u]] += 1
        for v in range(1, n):
            if not in_tree[v]:
                w = d[u, v] + pi[u] + pi[v]
                if w < best[v]:
                    best[v], parent[v] = w, u
    a, b = np.inf, np.inf
    ia, ib = -1, -1
    for v in range(1, n):
        w = d[0, v] + pi[0] + pi[v]
        if w < a:
            b, ib = a, ia
            a, ia = w, v
        elif w < b:
            b, ib = w, v
    total += a + b
    deg[0] = 2
    deg[ia] += 1
    deg[ib] += 1
    return total - 2.0 * pi.sum(), deg


@numba.njit(cache=True)
def _hk_bound(d, upper, iterations):
    """Held-Karp 1-tree lower bound of a closed tour, by subgradient ascent."""
    n = d.shape[0]
    pi = np.zeros(n)
    best = -np.inf
    step = 2.0
    for _ in range(iterations):
        lb, deg = _one_tree(d, pi)
        if lb > best:
            best = lb
        norm = 0.0
        for i in range(n):
            norm += (deg[i] - 2) ** 2
        if norm == 0:
            break  # the 1-tree is a tour: optimal
        t = step * (upper - lb) / norm
        for i in range(n):
            pi[i] += t * (deg[i] - 2)
        step *= 0.97
    return best


def lower_bound(dist: np.ndarray, start: int | None = None, upper: float | None = None,
                iterations: int = 300) -> float:
    """A proven lower bound on the shortest open route (Held-Karp 1-tree bound of the
    closed tour with the dummy node)."""
    dist = np.asarray(dist, dtype=np.float64)
    n = dist.shape[0]
    if n <= 2:
        return float(dist[0, 1]) if n == 2 else 0.0
    big = 1.0 + 2.0 * float(dist.sum())
    d = np.zeros((n + 1, n + 1))
    d[1:, 1:] = dist
    extra = 0.0
    if start is not None:
        d[0, 1:] = d[1:, 0] = big
        d[0, start + 1] = d[start + 1, 0] = 0.0
        extra = big
    if upper is None:
        upper = float(dist.sum())
    return max(0.0, float(_hk_bound(d, upper + extra, iterations)) - extra)


def best_route(dist: np.ndarray, start: int | None = None, seed: int = 0, ants: int = 10,
               iterations: int = 200) -> Tour:
    """ACS + 2-opt, then the exact optimum (small cases) or a lower bound, so the route
    comes with its gap; the exact route replaces a worse ACS route."""
    tour = open_route(dist, start=start, seed=seed, ants=ants, iterations=iterations)
    n = np.asarray(dist).shape[0]
    if n <= 2:
        tour.optimum = tour.length
        return tour
    if n <= HELD_KARP_MAX:
        exact = held_karp(dist, start)
        tour.optimum = exact.length
        if exact.length < tour.length - 1e-9:
            exact.method, exact.optimum = "held-karp", exact.length
            return exact
        return tour
    tour.bound = lower_bound(dist, start, upper=tour.length)
    return tour
