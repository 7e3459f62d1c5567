"""Exact vector clearance: how far points and segments are from what the platform hits."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import shapely

from .config import PlanConfig
from .floorplan import FloorPlan


@dataclass
class Obstacles:
    """Navigation obstacles (solid shapes filled, the rest as lines) and the floor edge."""

    geometry: np.ndarray
    tree: shapely.STRtree

    def distance(self, xy: np.ndarray) -> np.ndarray:
        """Exact distance of each point to the nearest obstacle (inf when there is none)."""
        return _in_threads(self._distance, np.asarray(xy, dtype=float).reshape(-1, 2))

    def _distance(self, xy: np.ndarray) -> np.ndarray:
        pts = shapely.points(xy)
        out = np.full(len(pts), np.inf)
        if len(self.geometry) and len(pts):
            idx, dist = self.tree.query_nearest(pts, return_distance=True, all_matches=False)
            out[idx[0]] = dist
        return out

    def clear(self, geoms: np.ndarray, radius: float) -> np.ndarray:
        """True for each geometry (point, segment) farther than ``radius`` from every obstacle."""
        return _in_threads(lambda part: self._clear(part, radius),
                           np.asarray(geoms, dtype=object))

    def _clear(self, geoms: np.ndarray, radius: float) -> np.ndarray:
        ok = np.ones(len(geoms), dtype=bool)
        if len(self.geometry) and len(geoms):
            hit = self.tree.query(geoms, predicate="dwithin", distance=radius * (1 - 1e-9))
            ok[hit[0]] = False
        return ok


#: from this many queries on, they are split between threads (shapely releases the GIL)
_CHUNK = 20_000


def _in_threads(fn, items: np.ndarray) -> np.ndarray:
    """fn over items, in one part per core when there are many."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else \
        (os.cpu_count() or 1)
    n = min(cores, len(items) // _CHUNK)
    if n <= 1:
        return fn(items)
    with ThreadPoolExecutor(n) as ex:
        return np.concatenate(list(ex.map(fn, np.array_split(items, n))))


def obstacles(plan: FloorPlan, config: PlanConfig, classes=None) -> Obstacles:
    """What a platform keeps clear of: the elements of ``classes`` (default: the navigation
    obstacles) and the floor's edge."""
    solid = set(config.solid_classes)
    classes = set(config.nav_obstacles if classes is None else classes)
    parts = []
    for geom, cls in zip(plan.geometry, plan.classes, strict=True):
        if cls not in classes:
            continue
        parts.append(geom if (geom.geom_type != "Polygon" or cls in solid) else geom.boundary)
    if not plan.floor.is_empty:
        parts.extend(shapely.get_parts(plan.floor.boundary))
    geometry = np.array(parts, dtype=object)
    return Obstacles(geometry=geometry, tree=shapely.STRtree(geometry))
