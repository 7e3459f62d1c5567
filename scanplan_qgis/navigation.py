"""Navigation: a graph over the free floor with the robot radius as clearance (paper 2.6).

The graph is a raster of cells whose centres keep the robot radius from every navigation
obstacle, measured exactly on the vector geometry, with moves to the 16 neighbours (the
8 kings' moves and the 8 knights' moves; a move needs the cells it passes over free too,
and a move near an obstacle is checked exactly, so every edge keeps the radius).
Doors are not obstacles, so a door wide enough for the robot joins its two rooms whether
or not a station may stand in it. Shortest paths come from Dijkstra and are then pulled
taut against the exact free space, so a leg is an any-angle polyline a robot can drive.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy import sparse
from scipy.sparse import csgraph
from scipy.spatial import cKDTree

from . import nav_graph
from .clearance import Obstacles
from .config import PlanConfig
from .errors import ScanPlanError
from .floorplan import FloorPlan


@dataclass
class Navigation:
    x0: float
    y0: float
    res: float
    free: np.ndarray  # bool raster, rows from the bottom: centre keeps the robot radius
    loose: np.ndarray  # bool raster: some point of the cell may keep the robot radius
    node: np.ndarray  # int64 raster: graph node of each free cell, -1 elsewhere
    graph: sparse.csr_matrix
    obstacles: Obstacles
    radius: float
    _cells: np.ndarray | None = field(default=None, repr=False)

    def centres(self, nodes: np.ndarray) -> np.ndarray:
        if self._cells is None:  # each node's flat raster index, found once
            self._cells = np.flatnonzero(self.node.ravel() >= 0)
        flat = self._cells[nodes]
        row, col = np.divmod(flat, self.free.shape[1])
        return np.column_stack((self.x0 + (col + 0.5) * self.res, self.y0 + (row + 0.5) * self.res))

    def node_at(self, xy: np.ndarray) -> np.ndarray:
        """Graph node for each point: its own cell, else the nearest free cell within
        two cells whose straight segment to the point keeps the clearance; -1 if none."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        ny, nx = self.free.shape
        out = np.full(len(xy), -1, dtype=np.int64)
        for k, (x, y) in enumerate(xy):
            c = int(math.floor((x - self.x0) / self.res))
            r = int(math.floor((y - self.y0) / self.res))
            best, best_d = -1, np.inf
            for dr in range(-2, 3):
                for dc in range(-2, 3):
                    rr, cc = r + dr, c + dc
                    if 0 <= rr < ny and 0 <= cc < nx and self.node[rr, cc] >= 0:
                        px, py = self.x0 + (cc + 0.5) * self.res, self.y0 + (rr + 0.5) * self.res
                        d = math.hypot(px - x, py - y)
                        if d < best_d and (d == 0 or (dr == 0 and dc == 0) or self.obstacles.clear(
                                np.array([shapely.LineString([(x, y), (px, py)])]),
                                self.radius)[0]):
                            best, best_d = int(self.node[rr, cc]), d
            out[k] = best
        return out


def navigation(plan: FloorPlan, obstacles: Obstacles, config: PlanConfig,
               bounds: tuple[float, float, float, float]) -> Navigation:
    res = config.nav_resolution
    x0, y0 = bounds[0], bounds[1]
    nx = int(math.ceil((bounds[2] - x0) / res))
    ny = int(math.ceil((bounds[3] - y0) / res))
    on_floor = _floor_mask(plan.floor, x0, y0, res, nx, ny)
    radius = nav_radius(config)
    loose_at = radius - res * math.sqrt(0.5)
    clearance = _clearance(obstacles, on_floor, x0, y0, res, (loose_at, radius))
    free = on_floor & (clearance >= radius)
    # a cell whose centre is within half a diagonal of free space may hold free points
    loose = on_floor & (clearance >= loose_at)
    node = np.full((ny, nx), -1, dtype=np.int64)
    node[free] = np.arange(int(free.sum()))  # row-major, as nav_graph numbers them


    def exact_clear(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        segs = shapely.linestrings(np.stack([a + (x0, y0), b + (x0, y0)], axis=1))
        return obstacles.clear(segs, radius)

    graph = nav_graph.build(free, node, clearance, res, radius, exact_clear)
    return Navigation(x0=x0, y0=y0, res=res, free=free, loose=loose, node=node, graph=graph,
                      obstacles=obstacles, radius=radius)


def _floor_mask(floor, x0: float, y0: float, res: float, nx: int, ny: int) -> np.ndarray:
    """Cells whose centre lies on the floor, rows from the bottom. A centre exactly on the
    floor's edge may fall either way; the edge is an obstacle, so such a cell is never
    free anyway."""
    from affine import Affine
    from rasterio import features

    if floor.is_empty:
        return np.zeros((ny, nx), dtype=bool)
    top = features.rasterize([(floor, 1)], out_shape=(ny, nx), fill=0, dtype="uint8",
                             transform=Affine(res, 0.0, x0, 0.0, -res, y0 + ny * res))
    return top[::-1].astype(bool)


#: boundary samples of the obstacles are at most this fraction of a cell apart
_SAMPLE = 0.25


def _clearance(obstacles: Obstacles, on_floor: np.ndarray, x0: float, y0: float,
               res: float, thresholds: tuple[float, ...]) -> np.ndarray:
    """Distance of each floor cell's centre to the nearest obstacle, exact wherever it
    decides a threshold, and elsewhere a lower bound within a cell of it (0 off the floor).

    The obstacles' outlines are sampled every quarter cell and the cells holding a
    sample (or, for solid shapes, whose centre they cover) marked; a distance transform
    gives each centre its distance D to the nearest marked centre. The true distance d
    then lies within e = res (sqrt(1/2) + 1/8) of D: the nearest obstacle point has a
    sample within res/8, in a cell whose centre is within res sqrt(1/2) of it, and the
    nearest marked centre has a sample that near. Only the centres with
    |D - threshold| <= e need the exact distance (a thin band along the obstacles)."""
    from scipy import ndimage

    ny, nx = on_floor.shape
    out = np.zeros((ny, nx))
    if not on_floor.any():
        return out
    if not len(obstacles.geometry):
        out[on_floor] = np.inf
        return out
    # obstacles within this margin of the raster count; farther ones decide nothing here
    pad = int(math.ceil(max(thresholds) / res)) + 4
    marked = np.zeros((ny + 2 * pad, nx + 2 * pad), dtype=bool)
    geoms = obstacles.geometry
    pts = shapely.get_coordinates(shapely.segmentize(geoms, res * _SAMPLE))  # rings too
    c = np.floor((pts[:, 0] - x0) / res).astype(np.int64) + pad
    r = np.floor((pts[:, 1] - y0) / res).astype(np.int64) + pad
    keep = (c >= 0) & (c < nx + 2 * pad) & (r >= 0) & (r < ny + 2 * pad)
    marked[r[keep], c[keep]] = True
    solid = np.isin(shapely.get_type_id(geoms), (3, 6))
    if solid.any():
        marked |= _floor_mask(shapely.union_all(geoms[solid]), x0 - pad * res, y0 - pad * res,
                              res, nx + 2 * pad, ny + 2 * pad)
    if not marked.any():  # no obstacle near the raster
        far = np.zeros_like(on_floor)
        out[on_floor] = np.inf
    else:
        approx = ndimage.distance_transform_edt(~marked)[pad:pad + ny, pad:pad + nx] * res
        e = res * (math.sqrt(0.5) + _SAMPLE / 2) * (1 + 1e-9)
        far = np.zeros_like(on_floor)
        for t in thresholds:
            far |= np.abs(approx - t) <= e
        far &= on_floor
        out[on_floor] = np.maximum(approx[on_floor] - e, 0.0)
    rr, cc = np.nonzero(far)
    out[rr, cc] = obstacles.distance(np.column_stack((x0 + (cc + 0.5) * res,
                                                      y0 + (rr + 0.5) * res)))
    return out


def nav_radius(config: PlanConfig) -> float:
    """The clearance the graph keeps: the robot radius, and never less than half the
    longest move (a knight's move), so that no move can jump over a thin wall."""
    return max(config.robot_radius, config.nav_resolution * math.sqrt(5) / 2 * 1.001)


@dataclass
class Distances:
    nodes: np.ndarray  # graph node of each point
    matrix: np.ndarray  # (n, n) shortest drivable distances, m (inf when unreachable)
    stations: StationGraph | None = None  # for many points: the graph between them


@dataclass
class StationGraph:
    """Distances between many points without a Dijkstra over the whole floor per point.

    Exact edges: every pair in plain sight of each other (a straight segment keeping the
    radius: the true shortest path) and each point's nearest points by a Dijkstra that
    stops at them. Where those leave parts of the floor unjoined, one Dijkstra from all
    points at once adds the cheapest path across each border of their geodesic Voronoi
    regions. Distances between other pairs are shortest paths in this graph: real
    drivable paths through the points between, exact wherever the true shortest path
    passes near them."""

    of_point: np.ndarray  # vertex (unique node) of each point
    roots: np.ndarray  # graph node of each vertex
    hop: np.ndarray  # (k, k) predecessors of the vertex graph's shortest paths
    how: dict  # (vertex a, vertex b) -> "straight", "grid" or (node in a, node in b)
    pred: np.ndarray | None  # the all-points shortest-path tree, when it ran
    search: nav_graph.AStar | None = None  # for the legs, made on the first


#: beyond this many points, distances come from a StationGraph instead of one Dijkstra
#: over the whole floor per point
DIRECT_MAX = 30
NEAREST = 10  # each point's nearest points by a bounded Dijkstra
NEAREST_LIMIT = 40.0  # m: how far that Dijkstra looks


def distances(nav: Navigation, xy: np.ndarray, names: list[str]) -> Distances:
    """All-pairs drivable distances between points (stations, the start)."""
    nodes = nav.node_at(xy)
    bad = [names[i] for i in np.flatnonzero(nodes < 0)]
    if bad:
        raise ScanPlanError(
            f"{', '.join(bad)}: no free space within reach for the robot (--robot-radius "
            f"{nav.radius} m); move them or lower --robot-radius")
    if len(nodes) > DIRECT_MAX and len(np.unique(nodes)) > 1:
        return _station_distances(nav, np.asarray(xy, dtype=float), nodes)
    n_nodes = nav.graph.shape[0]
    chunk = max(1, int(2e7 // max(1, n_nodes)))
    mat = np.empty((len(nodes), len(nodes)))
    for s in range(0, len(nodes), chunk):
        d = csgraph.dijkstra(nav.graph, directed=False, indices=nodes[s:s + chunk])
        mat[s:s + chunk] = d[:, nodes]
    # the offsets from each point to its node's centre
    off = np.hypot(*(nav.centres(nodes) - np.asarray(xy, dtype=float)).T)
    mat = mat + off[:, None] + off[None, :]
    np.fill_diagonal(mat, 0.0)
    return Distances(nodes=nodes, matrix=mat)


def _station_distances(nav: Navigation, xy: np.ndarray, nodes: np.ndarray) -> Distances:
    roots, of_point = np.unique(nodes, return_inverse=True)
    k = len(roots)
    g = nav.graph
    target_of = np.full(g.shape[0], -1, dtype=np.int64)
    target_of[roots] = np.arange(k)
    xy_roots = nav.centres(roots)
    sa, sb, sd = _straight_pairs(nav, xy_roots)
    # A point whose nearest points are all in plain sight needs no search: any other
    # point's path is at least its straight distance, so those are its nearest by path.
    want = min(NEAREST, k - 1)
    seen = sparse.csr_matrix((np.ones(len(sa), dtype=bool), (sa, sb)), shape=(k, k))
    seen = seen + seen.T
    _, close = cKDTree(xy_roots).query(xy_roots, k=want + 1)
    close = close[:, 1:]
    needs = ~np.asarray(seen[np.repeat(np.arange(k), want), close.ravel()]).reshape(
        k, want).all(axis=1)
    search = np.flatnonzero(needs)
    near_t, near_d = nav_graph.nearest_targets(g.indptr, g.indices, g.data, roots[search],
                                               target_of, want, NEAREST_LIMIT)
    src = np.repeat(search, near_t.shape[1])
    ok = near_t.ravel() >= 0
    ga, gb, gd = src[ok], near_t.ravel()[ok], near_d.ravel()[ok]
    how: dict = {}
    for a, b in zip(ga.tolist(), gb.tolist(), strict=True):
        how[a, b] = how[b, a] = "grid"
    for a, b in zip(sa.tolist(), sb.tolist(), strict=True):
        how[a, b] = how[b, a] = "straight"  # never longer than the grid's path
    ea, eb, ed = np.concatenate([ga, sa]), np.concatenate([gb, sb]), np.concatenate([gd, sd])
    pred = None
    # the parts the floor joins must be joined here too
    _, floor_part = csgraph.connected_components(g, directed=False)
    n_floor = len(np.unique(floor_part[roots]))
    between = _min_graph(ea, eb, ed, k)
    if csgraph.connected_components(between, directed=False)[0] > n_floor:
        dist, pred, source = csgraph.dijkstra(g, directed=False, indices=roots,
                                              min_only=True, return_predecessors=True)
        region = np.where(source >= 0, target_of[np.maximum(source, 0)], -1)
        u, v, cost = nav_graph.boundary_edges(g.indptr, g.indices, g.data, region, dist)
        ru, rv = region[u], region[v]
        order = np.lexsort((cost, rv, ru))  # the cheapest crossing of each border
        u, v, cost, ru, rv = u[order], v[order], cost[order], ru[order], rv[order]
        first = np.r_[True, (np.diff(ru) != 0) | (np.diff(rv) != 0)] if len(ru) else \
            np.zeros(0, dtype=bool)
        new = first & np.array([(a, b) not in how for a, b in zip(ru.tolist(), rv.tolist(),
                                                                  strict=True)], dtype=bool)
        for a, b, x, y in zip(ru[new].tolist(), rv[new].tolist(), u[new].tolist(),
                              v[new].tolist(), strict=True):
            how[a, b], how[b, a] = (x, y), (y, x)
        between = _min_graph(np.r_[ea, ru[new]], np.r_[eb, rv[new]], np.r_[ed, cost[new]], k)
    d, hop = csgraph.dijkstra(between, directed=False, return_predecessors=True)
    off = np.hypot(*(nav.centres(nodes) - xy).T)
    mat = d[of_point][:, of_point] + off[:, None] + off[None, :]
    np.fill_diagonal(mat, 0.0)
    return Distances(nodes=nodes, matrix=mat,
                     stations=StationGraph(of_point=of_point, roots=roots, hop=hop, how=how,
                                           pred=pred))


def _min_graph(a: np.ndarray, b: np.ndarray, w: np.ndarray, k: int) -> sparse.csr_matrix:
    """Symmetric sparse graph keeping the cheapest of parallel edges."""
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    order = np.lexsort((w, hi, lo))
    lo, hi, w = lo[order], hi[order], w[order]
    first = np.r_[True, (np.diff(lo) != 0) | (np.diff(hi) != 0)] if len(lo) else \
        np.zeros(0, dtype=bool)
    lo, hi, w = lo[first], hi[first], np.maximum(w[first], 1e-9)
    return sparse.csr_matrix((np.r_[w, w], (np.r_[lo, hi], np.r_[hi, lo])), shape=(k, k))


#: points closer than this (m) are tested for a straight drivable segment between them
STRAIGHT_RANGE = 15.0


def _straight_pairs(nav: Navigation, xy: np.ndarray):
    """Pairs of points (i < j) within STRAIGHT_RANGE joined by a straight segment that
    keeps the robot radius, with its length."""
    pairs = cKDTree(xy).query_pairs(STRAIGHT_RANGE, output_type="ndarray")
    if not len(pairs):
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    a, b = pairs[:, 0], pairs[:, 1]
    ok = nav.obstacles.clear(shapely.linestrings(np.stack([xy[a], xy[b]], axis=1)),
                             nav.radius)
    a, b = a[ok], b[ok]
    return a, b, np.hypot(*(xy[a] - xy[b]).T)


def station_leg(nav: Navigation, dist: Distances, i: int, j: int, a_xy,
                b_xy) -> shapely.LineString:
    """The drivable polyline between points i and j along the station graph, pulled
    taut."""
    sg = dist.stations
    ra, rb = int(sg.of_point[i]), int(sg.of_point[j])
    hops = [rb]
    while hops[-1] != ra:
        h = int(sg.hop[ra, hops[-1]])
        if h < 0:
            raise ScanPlanError("internal: a leg between connected stations has no path")
        hops.append(h)
    hops.reverse()
    chain: list[int] = [int(sg.roots[ra])]
    g = nav.graph
    for p, q in zip(hops[:-1], hops[1:], strict=True):
        how = sg.how[p, q]
        if how == "straight":
            chain.append(int(sg.roots[q]))
        elif how == "grid":
            if sg.search is None:
                c = nav.centres(np.arange(g.shape[0]))
                sg.search = nav_graph.AStar(g, np.ascontiguousarray(c[:, 0]),
                                            np.ascontiguousarray(c[:, 1]))
            chain += sg.search.path(sg.roots[p], sg.roots[q]).tolist()[1:]
        else:
            chain += _to_root(sg.pred, how[0])[::-1][1:] + _to_root(sg.pred, how[1])
    pts = np.vstack([np.asarray(a_xy, float), _turns(nav.centres(np.array(chain))),
                     np.asarray(b_xy, float)])
    return _polyline(nav, pts, a_xy, b_xy)


def _turns(pts: np.ndarray) -> np.ndarray:
    """The grid path's vertices where it turns: a straight run between two turns is
    already taut, and string pulling then tries far fewer shortcuts."""
    if len(pts) <= 2:
        return pts
    step = np.diff(pts, axis=0)
    cross = step[:-1, 0] * step[1:, 1] - step[:-1, 1] * step[1:, 0]
    dot = (step[:-1] * step[1:]).sum(axis=1)
    turn = (np.abs(cross) > 1e-12) | (dot <= 0)
    return pts[np.r_[True, turn, True]]


def _to_root(pred: np.ndarray, x: int) -> list[int]:
    out = [int(x)]
    while pred[out[-1]] >= 0:
        out.append(int(pred[out[-1]]))
    return out


def check_connected(dist: Distances, names: list[str], radius: float, anchor: int = 0) -> None:
    """Fail with the names of the points the anchor cannot reach."""
    lost = np.flatnonzero(~np.isfinite(dist.matrix[anchor]))
    if len(lost):
        shown = ", ".join(names[i] for i in lost[:12]) + (" ..." if len(lost) > 12 else "")
        raise ScanPlanError(
            f"{len(lost)} station(s) cannot be reached from {names[anchor]} with --robot-radius "
            f"{radius} m: {shown}; check that the doors between the rooms are open in the "
            "drawing, lower --robot-radius, or plan with --reachable-only or --bridge")


def leg(nav: Navigation, a_xy, b_xy, a_node: int, b_node: int,
        pred: np.ndarray | None = None) -> shapely.LineString:
    """The drivable polyline from a to b: Dijkstra on the grid, then pulled taut.
    ``pred`` are Dijkstra's predecessors from ``a_node``, when already known."""
    if pred is None:
        _, pred = csgraph.dijkstra(nav.graph, directed=False, indices=a_node,
                                   return_predecessors=True)
    chain = [b_node]
    while chain[-1] != a_node:
        p = pred[chain[-1]]
        if p < 0:
            raise ScanPlanError("internal: a leg between connected stations has no path")
        chain.append(int(p))
    pts = np.vstack([np.asarray(a_xy, float), nav.centres(np.array(chain[::-1])),
                     np.asarray(b_xy, float)])
    return _polyline(nav, pts, a_xy, b_xy)


def _polyline(nav: Navigation, pts: np.ndarray, a_xy, b_xy) -> shapely.LineString:
    pts = pts[np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)]]
    return shapely.LineString(_pull_taut(pts, nav)) if len(pts) >= 2 else \
        shapely.LineString([a_xy, b_xy])


#: up to this many stops, the route is solved on the taut legs' lengths between every
#: pair (any-angle, close to the true shortest paths), not on the grid's distances
TAUT_MAX = 30


def taut_legs(nav: Navigation, xy: np.ndarray, nodes: np.ndarray, reach: np.ndarray) -> dict:
    """Taut legs between every pair of points that ``reach`` says are connected:
    {(i, j): LineString from i to j}, i < j."""
    out = {}
    for i in range(len(nodes) - 1):
        if not reach[i, i + 1:].any():
            continue
        _, pred = csgraph.dijkstra(nav.graph, directed=False, indices=nodes[i],
                                   return_predecessors=True)
        for j in range(i + 1, len(nodes)):
            if reach[i, j]:
                out[i, j] = leg(nav, xy[i], xy[j], nodes[i], nodes[j], pred)
    return out


def _pull_taut(pts: np.ndarray, nav: Navigation) -> np.ndarray:
    """Greedy string pulling: from each kept vertex jump to the farthest vertex that a
    straight segment reaches with the robot's clearance (exact vector test).

    A segment that keeps the clearance only crosses cells of ``nav.loose``, so the fast
    raster test over those cells rules vertices out without ever ruling out a good one.
    """
    if len(pts) <= 2:
        return pts
    from .visibility import segment_clear

    cells = (pts - (nav.x0, nav.y0)) / nav.res
    out = [0]
    i = 0
    while i < len(pts) - 1:
        nxt = i + 1  # a grid move is always allowed
        for j in range(len(pts) - 1, i + 1, -1):  # farthest first
            if segment_clear(nav.loose, cells[i, 0], cells[i, 1], cells[j, 0], cells[j, 1]) \
                    and _clear(nav, pts[i], pts[j]):
                nxt = j
                break
        i = nxt
        out.append(i)
    return pts[out]


def _clear(nav: Navigation, a, b) -> bool:
    return bool(nav.obstacles.clear(np.array([shapely.LineString([a, b])]), nav.radius)[0])
