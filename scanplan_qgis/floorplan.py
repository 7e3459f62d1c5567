"""FloorPlan: the semantic geometry every reader produces, in local metres.

Coordinates are shifted to a local origin near the plan, so that georeferenced drawings
with coordinates near 500 000 m lose no precision; ``to_world`` takes them back to the
output CRS (a similarity transform: shift, rotation, scale).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from .classes import AREA_CLASSES, CLASSES
from .errors import ScanPlanError

Affine6 = tuple[float, float, float, float, float, float]  # shapely's [a, b, d, e, xoff, yoff]


@dataclass
class Record:
    """One element as a reader found it, before the local shift."""

    geometry: BaseGeometry  # LineString for open linework, Polygon for closed shapes
    cls: str
    element_id: str
    layer: str


@dataclass
class FloorPlan:
    geometry: np.ndarray  # object array of shapely geometries, local metres
    classes: np.ndarray  # str, one per geometry
    element_ids: np.ndarray  # str: DXF handle (of the top-level INSERT for blocks) or feature id
    layers: np.ndarray  # str: source layer
    floor: BaseGeometry  # navigable floor area (Polygon or MultiPolygon), local metres
    rooms: list[BaseGeometry]
    to_world: Affine6  # local metres -> output CRS coordinates
    crs: str | None  # WKT or authority string of the output CRS, None for a local drawing
    source: str
    units: str
    unmapped_layers: dict[str, int] = field(default_factory=dict)
    mapped_layers: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    floor_inferred: bool = False  # the floor came from the walls (no floor layer)
    openings: list[BaseGeometry] = field(default_factory=list)  # inferred door openings
    #: per element id: what the crew needs to know of it ({"name": ..., "type": ...})
    element_info: dict[str, dict] = field(default_factory=dict)
    #: per geometry: True when the element is controlled in this phase (a target when its
    #: class is); None = every element (IFC type and property filters set it)
    controlled: np.ndarray | None = None
    storey: str | None = None  # the building storey this plan cuts (IFC)
    #: one per room: its element id (IfcSpace GlobalId, feature id), "" when the room
    #: was formed from loose lines
    room_ids: list[str] = field(default_factory=list)

    def room_id(self, i: int) -> str:
        """The room's own id, else a name from its position in ``rooms``."""
        own = self.room_ids[i] if i < len(self.room_ids) else ""
        return own or f"room{i + 1}"

    def of_class(self, classes) -> np.ndarray:
        """Boolean mask of the elements whose class is one of ``classes``."""
        return np.isin(self.classes, list(classes))

    def counts(self) -> dict[str, int]:
        return {c: int((self.classes == c).sum()) for c in CLASSES if (self.classes == c).any()}

    def world_xy(self, xy: np.ndarray) -> np.ndarray:
        """Local metres -> output CRS coordinates, for an (n, 2) array."""
        a, b, d, e, xo, yo = self.to_world
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return np.column_stack((a * xy[:, 0] + b * xy[:, 1] + xo, d * xy[:, 0] + e * xy[:, 1] + yo))

    def local_xy(self, xy: np.ndarray) -> np.ndarray:
        """Output CRS coordinates -> local metres (the inverse of ``world_xy``)."""
        a, b, d, e, xo, yo = self.to_world
        det = a * e - b * d
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        x, y = xy[:, 0] - xo, xy[:, 1] - yo
        return np.column_stack(((e * x - b * y) / det, (-d * x + a * y) / det))

    def world_geometry(self, geoms):
        """Local metres -> output CRS, for one geometry or an array of them."""
        return shapely.transform(geoms, self.world_xy)


def similarity(origin: tuple[float, float], rotation_deg: float, scale: float) -> Affine6:
    """The affine [a, b, d, e, xoff, yoff] of world = origin + scale * R(rotation) * local."""
    t = math.radians(rotation_deg)
    c, s = scale * math.cos(t), scale * math.sin(t)
    return (c, -s, s, c, float(origin[0]), float(origin[1]))


def compose(outer: Affine6, inner: Affine6) -> Affine6:
    """outer after inner."""
    a1, b1, d1, e1, x1, y1 = outer
    a2, b2, d2, e2, x2, y2 = inner
    return (a1 * a2 + b1 * d2, a1 * b2 + b1 * e2, d1 * a2 + e1 * d2, d1 * b2 + e1 * e2,
            a1 * x2 + b1 * y2 + x1, d1 * x2 + e1 * y2 + y1)


def floor_from_rings(polygons: list[BaseGeometry]) -> BaseGeometry:
    """Floor area from closed outlines: a ring inside the area so far is a hole (an atrium),
    a ring inside a hole is an island again, rings side by side are united."""
    area = shapely.Polygon()
    seen: list[BaseGeometry] = []
    for poly in sorted(polygons, key=lambda p: -p.area):
        if poly.is_empty or poly.area <= 0:
            continue
        # an outline drawn twice (a hatch and its boundary polyline) is one ring, not a
        # ring and a hole that cancels it
        if any(_same_area(poly, s) for s in seen):
            continue
        seen.append(poly)
        if area.contains(poly.buffer(-1e-6)) and not area.is_empty:
            area = area.difference(poly)
        else:
            area = area.union(poly)
    return shapely.make_valid(area)


def _same_area(a: BaseGeometry, b: BaseGeometry, rel: float = 1e-6) -> bool:
    eps = rel * max(a.area, b.area)
    return abs(a.area - b.area) <= eps and a.symmetric_difference(b).area <= eps


def build(records: list[Record], *, source: str, units: str, to_world: Affine6,
          crs: str | None, unmapped: dict[str, int], mapped: dict[str, str],
          notes: list[str]) -> FloorPlan:
    """Shift records to a local origin and assemble the floor area and rooms."""
    if not records:
        raise ScanPlanError(
            f"{source}: no drawable elements on any mapped layer; layers found: "
            f"{_layer_list(unmapped, mapped)}; map them with --layer CLASS=GLOB")
    geoms = np.array([r.geometry for r in records], dtype=object)
    xmin, ymin, _, _ = shapely.total_bounds(geoms)
    # a round local origin keeps coordinates readable and small
    ox, oy = math.floor(xmin), math.floor(ymin)
    geoms = shapely.transform(geoms, lambda c: c - np.array([ox, oy]))
    to_world = compose(to_world, (1.0, 0.0, 0.0, 1.0, float(ox), float(oy)))
    classes = np.array([r.cls for r in records], dtype=object)

    floor_parts = [g for g, c in zip(geoms, classes, strict=True) if c == "floor"]
    rings: list[BaseGeometry] = [g for g in floor_parts if g.geom_type == "Polygon"]
    loose = [g for g in floor_parts if g.geom_type != "Polygon"]
    if loose:
        # polygonize gives faces: nested loops make an annulus and the disc inside it.
        # Their outer rings go through the nesting rule, so the disc becomes a hole.
        faces = shapely.get_parts(shapely.polygonize(
            shapely.get_parts(shapely.node(shapely.union_all(loose)))))
        rings += [shapely.Polygon(f.exterior) for f in faces]
    floor = floor_from_rings(rings) if rings else shapely.Polygon()

    room_parts = [(g, r.element_id) for g, c, r in zip(geoms, classes, records, strict=True)
                  if c == "room"]
    rooms = [g for g, _ in room_parts if g.geom_type == "Polygon" and g.area > 0]
    room_ids = [str(i) for g, i in room_parts if g.geom_type == "Polygon" and g.area > 0]
    loose_rooms = [g for g, _ in room_parts if g.geom_type != "Polygon"]
    if loose_rooms:
        formed = [p for p in shapely.get_parts(shapely.polygonize(
            shapely.get_parts(shapely.node(shapely.union_all(loose_rooms))))) if p.area > 0]
        rooms += formed
        room_ids += [""] * len(formed)

    keep = ~np.isin(classes, list(AREA_CLASSES))
    plan = FloorPlan(
        geometry=geoms[keep], classes=classes[keep].astype(str),
        element_ids=np.array([r.element_id for r in records], dtype=object)[keep].astype(str),
        layers=np.array([r.layer for r in records], dtype=object)[keep].astype(str),
        floor=floor, rooms=rooms, to_world=to_world, crs=crs, source=source, units=units,
        unmapped_layers=dict(unmapped), mapped_layers=dict(mapped), notes=list(notes),
        room_ids=room_ids)
    return plan


def _layer_list(unmapped: dict[str, int], mapped: dict[str, str]) -> str:
    names = sorted(set(unmapped) | set(mapped))
    return ", ".join(repr(n) for n in names) if names else "none"


def check_usable(plan: FloorPlan, targets) -> None:
    """Fail early, with the layers that were found, when nothing can be planned."""
    layers = _layer_list(plan.unmapped_layers, plan.mapped_layers)
    if not plan.of_class(targets).any():
        raise ScanPlanError(
            f"{plan.source}: no target elements ({', '.join(targets)}) found; layers found: "
            f"{layers}; map the wall layer with --layer wall=GLOB")
    if plan.floor.is_empty or plan.floor.area <= 0:
        raise ScanPlanError(
            f"{plan.source}: no floor boundary: no closed outline on a floor layer; layers "
            f"found: {layers}; draw the floor outline or map it with --layer floor=GLOB")


#: a building's plausible extent, m: outside it the drawing's unit is probably wrong
PLAUSIBLE_EXTENT = (4.0, 1000.0)


def units_hint(plan: FloorPlan) -> str | None:
    """A warning when the plan's extent is implausible for a building in its unit, with
    the --units values that would make sense."""
    from .config import UNITS_TO_M

    if plan.units not in UNITS_TO_M or not len(plan.geometry):
        return None
    x0, y0, x1, y1 = shapely.total_bounds(plan.geometry)
    size = max(x1 - x0, y1 - y0)
    lo, hi = PLAUSIBLE_EXTENT
    if lo <= size <= hi or size <= 0:
        return None
    raw = size / UNITS_TO_M[plan.units]  # the extent in drawing units
    fits = [(u, raw * f) for u, f in UNITS_TO_M.items() if lo <= raw * f <= hi and u != "km"]
    options = ", ".join(f"--units {u} ({v:.0f} m)" for u, v in fits) or "none"
    return (f"the drawing spans {size:.3g} m in its unit ({plan.units}), implausible for a "
            f"building; units that would fit: {options}")
