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
from dataclasses import dataclass

import numpy as np
import shapely
from scipy import sparse
from scipy.sparse import csgraph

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

    def centres(self, nodes: np.ndarray) -> np.ndarray:
        flat = np.flatnonzero(self.node.ravel() >= 0)[nodes]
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


def distances(nav: Navigation, xy: np.ndarray, names: list[str]) -> Distances:
    """All-pairs drivable distances between points (stations, the start)."""
    nodes = nav.node_at(xy)
    bad = [names[i] for i in np.flatnonzero(nodes < 0)]
    if bad:
        raise ScanPlanError(
            f"{', '.join(bad)}: no free space within reach for the robot (--robot-radius "
            f"{nav.radius} m); move them or lower --robot-radius")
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
