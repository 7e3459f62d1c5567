"""plan(): the whole method, stage after stage, on plain dataclasses."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy import sparse
from scipy.sparse import csgraph

from .candidates import Candidates, candidates
from .classes import AREA_CLASSES, CLASSES
from .clearance import Obstacles, obstacles
from .config import PlanConfig
from .discretise import Grid, discretise
from .doors import Door, doors
from .errors import ScanPlanError
from .floorplan import FloorPlan, check_usable, units_hint
from .infer import infer_floor
from .navigation import (
    TAUT_MAX,
    Navigation,
    check_connected,
    distances,
    leg,
    navigation,
    station_leg,
    taut_legs,
)
from .readers import read_plan
from .route import Tour, best_route
from .selection import Selection, _greedy_order, fixed_selection, select
from .visibility import Visibility, visibility

#: progress(stage, fraction 0..1, message)
Progress = Callable[[str, float, str], None]

STAGES = ("read", "discretise", "candidates", "visibility", "selection", "navigation", "route")


@dataclass
class PlanResult:
    config: PlanConfig
    plan: FloorPlan
    grid: Grid
    candidates: Candidates
    doors: list[Door]
    observers: np.ndarray  # (n, 2): candidates, then door stations
    visibility: Visibility
    selection: Selection
    navigation: Navigation
    order: np.ndarray  # observer indices of the stations, in visiting order
    legs: list[shapely.LineString]  # drivable paths between consecutive stops
    start: np.ndarray | None  # local xy of the start, when given
    timings: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    routed: bool = True  # False: the order is the selection's, there are no legs
    tour: Tour | None = None  # the solved order on the drivable-distance matrix
    drivable: list[bool] = field(default_factory=list)  # per leg: False for a --bridge leg
    requirements: object = None  # requirements.Requirements: columns, registration overlap

    @property
    def n_candidates(self) -> int:
        return len(self.candidates)

    @property
    def route_length(self) -> float:
        return float(sum(g.length for g in self.legs))

    def station_kind(self, obs: int) -> str:
        return "grid" if obs < self.n_candidates else "door"


class _Stages:
    """Times each stage and reports its start and end to the progress callback."""

    def __init__(self, progress: Progress | None):
        self.progress = progress or (lambda stage, fraction, message: None)
        self.timings: dict[str, float] = {}
        self._t0 = 0.0

    def start(self, name: str) -> None:
        self.progress(name, 0.0, "")
        self._t0 = time.perf_counter()

    def done(self, name: str, message: str = "") -> None:
        self.timings[name] = time.perf_counter() - self._t0
        self.progress(name, 1.0, message)


@dataclass
class Prepared:
    plan: FloorPlan
    grid: Grid
    obstacles: Obstacles  # what the platform cannot drive through
    station_obstacles: Obstacles  # what a station keeps clear of: every element
    stages: _Stages


def prepare(source: str | FloorPlan, config: PlanConfig,
            progress: Progress | None = None) -> Prepared:
    """Read and discretise: what every algorithm starts from."""
    st = _Stages(progress)
    st.start("read")
    fp = read_plan(source, config) if isinstance(source, str) else source
    # a grid's unit is its resolution; only a drawing's header can lie about its unit
    hint = units_hint(fp) if fp.source.lower().endswith(".dxf") else None
    if hint:
        fp.notes.append(hint)
    try:
        if fp.of_class(config.targets).any() and (fp.floor.is_empty or fp.floor.area <= 0):
            inf = infer_floor(fp, config)
            fp = dataclasses.replace(fp, floor=inf.floor, rooms=fp.rooms or inf.rooms,
                                     room_ids=fp.room_ids if fp.rooms else [],
                                     openings=inf.openings, floor_inferred=True,
                                     notes=fp.notes + inf.notes)
        check_usable(fp, config.targets)
    except ScanPlanError as exc:
        if hint:  # a wrong unit is the likeliest cause: say so in the same line
            raise ScanPlanError(f"{exc}; note: {hint}") from None
        raise
    st.done("read", f"{len(fp.geometry)} elements")
    st.start("discretise")
    grid = discretise(fp, config)
    if grid.n_targets == 0:
        raise ScanPlanError(f"{fp.source}: the target elements left no target cell")
    st.done("discretise", f"{grid.shape[1]} x {grid.shape[0]} cells, {grid.n_targets} targets")
    every = [c for c in CLASSES if c not in AREA_CLASSES]
    return Prepared(plan=fp, grid=grid, obstacles=obstacles(fp, config),
                    station_obstacles=obstacles(fp, config, every), stages=st)


def plan(source: str | FloorPlan, config: PlanConfig | None = None,
         progress: Progress | None = None, *, candidates_xy: np.ndarray | None = None,
         stations_xy: np.ndarray | None = None, route: bool = True) -> PlanResult:
    """Plan the scan stations and their route for a floor plan file (or a FloorPlan).

    ``candidates_xy`` replaces the candidate grid by given points; ``stations_xy`` skips
    the selection and routes the given stations; ``route=False`` stops after the
    selection. Given points are in the output CRS, like everything a user sees.
    """
    config = (config or PlanConfig()).validate()
    pre = prepare(source, config, progress)
    fp, grid, obs_geom, st = pre.plan, pre.grid, pre.obstacles, pre.stages
    progress = st.progress
    timings = st.timings

    st.start("candidates")
    given = stations_xy if stations_xy is not None else candidates_xy
    if given is not None:
        cands = given_points(fp, pre.station_obstacles, given,
                             "--stations" if stations_xy is not None else "--candidates")
    else:
        cands = candidates(fp, grid, pre.station_obstacles, config)
    door_list = doors(fp) if config.doors_as_stations and stations_xy is None else []
    door_xy = np.array([d.centre for d in door_list], dtype=float).reshape(-1, 2)
    observers = np.vstack([cands.xy, door_xy])
    st.done("candidates", f"{len(cands)} candidates")

    st.start("visibility")
    vis = visibility(grid, observers, config,
                     progress=lambda f, m: progress("visibility", min(f, 0.99), m))
    st.done("visibility", f"{vis.matrix.nnz:,} sightlines")

    st.start("navigation")
    x0, y0 = grid.x0, grid.y0
    bounds = (x0, y0, x0 + grid.shape[1] * grid.res, y0 + grid.shape[0] * grid.res)
    nav = navigation(fp, obs_geom, config, bounds)
    start_local = None
    if config.start is not None:
        start_local = fp.local_xy(np.array(config.start, dtype=float))[0]
        if not shapely.contains_xy(fp.floor, *start_local) or nav.node_at(start_local)[0] < 0:
            raise ScanPlanError(
                f"--start {config.start[0]} {config.start[1]}: not on the drivable floor "
                f"(robot radius {config.robot_radius} m); give a point inside a room")
    eligible = np.ones(len(observers), dtype=bool)
    eligible[len(cands):] = False
    notes: list[str] = []
    if config.reachable_only:
        eligible = _reachable(nav, observers, start_local, eligible, notes)
    forced = np.arange(len(cands), len(observers))
    if len(forced):  # a door the robot cannot stand in (an exit, a narrow door) gets none
        drivable = nav.node_at(observers[forced]) >= 0
        for i in forced[~drivable]:
            x, y = fp.world_xy(observers[i])[0]
            notes.append(f"door at ({x:.2f}, {y:.2f}): the robot cannot stand in it "
                         "(an exit, or narrower than the robot); no door station there")
        forced = forced[drivable]
    st.done("navigation", f"{nav.graph.shape[0]:,} nodes")

    st.start("selection")
    if stations_xy is not None:
        # what the regular grid could see makes the given stations' coverage comparable
        try:
            grid_cov = visibility(grid, candidates(fp, grid, pre.station_obstacles, config).xy,
                                  config).coverable
        except ScanPlanError:  # no grid candidate fits: compare with the stations alone
            grid_cov = np.zeros(grid.n_targets, dtype=bool)
        sel = fixed_selection(vis.matrix, config, grid_cov)
    else:
        sel = select(vis.matrix, config, forced=forced, eligible=eligible,
                     target_class=grid.target_class)
    req = _requirements(fp, grid, vis, sel, observers, eligible, forced, config, notes)
    st.done("selection", f"{len(sel.stations)} stations, coverage {sel.coverage:.3f}")
    stations = sel.stations
    if not route:
        return PlanResult(config=config, plan=fp, grid=grid, candidates=cands,
                          doors=door_list, observers=observers, visibility=vis, selection=sel,
                          navigation=nav, order=stations, legs=[], start=start_local,
                          timings=timings, notes=fp.notes + notes, routed=False,
                          requirements=req)

    st.start("route")
    names = [f"station {k + 1} ({fp.world_xy(observers[i])[0][0]:.2f}, "
             f"{fp.world_xy(observers[i])[0][1]:.2f})" for k, i in enumerate(stations)]
    pts = observers[stations]
    if start_local is not None:
        pts = np.vstack([start_local, pts])
        names = ["the start"] + names
    dist = distances(nav, pts, names)
    if not config.bridge:
        check_connected(dist, names, config.robot_radius)
    reach = np.isfinite(dist.matrix)
    matrix, cache = dist.matrix.copy(), {}
    if len(pts) <= TAUT_MAX:  # route on the any-angle legs themselves
        cache = taut_legs(nav, pts, dist.nodes, reach)
        for (i, j), g in cache.items():
            matrix[i, j] = matrix[j, i] = g.length
    penalty = 0.0
    if not reach.all():  # --bridge: parts without a door between them, joined straight
        euclid = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        penalty = 1000.0 + 10.0 * float(matrix[reach].max(initial=0.0) + euclid.max())
        matrix[~reach] = euclid[~reach] + penalty  # as few bridges as possible, then short
        n_parts = len({tuple(row) for row in reach})
        notes.append(f"--bridge: the stations lie in {n_parts} parts of the floor that no "
                     "drivable path joins; the route joins them by straight legs marked "
                     "not drivable")
    tour = best_route(matrix, start=0 if start_local is not None else None,
                      seed=config.seed, ants=config.aco_ants, iterations=config.aco_iterations)
    legs, drivable = [], []
    for a, b in zip(tour.order[:-1], tour.order[1:], strict=True):
        drivable.append(bool(reach[a, b]))
        if not reach[a, b]:
            legs.append(shapely.LineString([pts[a], pts[b]]))
        elif (a, b) in cache:
            legs.append(cache[a, b])
        elif (b, a) in cache:
            legs.append(shapely.reverse(cache[b, a]))
        elif dist.stations is not None:
            legs.append(station_leg(nav, dist, int(a), int(b), pts[a], pts[b]))
        else:
            legs.append(leg(nav, pts[a], pts[b], dist.nodes[a], dist.nodes[b]))
    if penalty:  # the tour's own length and bounds count the penalties: report metres
        n_bridges = len(drivable) - sum(drivable)
        tour.length -= n_bridges * penalty
        tour.optimum = tour.bound = None
    stops = tour.order[1:] - 1 if start_local is not None else tour.order
    order = stations[stops]
    st.done("route", f"{sum(g.length for g in legs):.1f} m")

    return PlanResult(config=config, plan=fp, grid=grid, candidates=cands, doors=door_list,
                      observers=observers, visibility=vis, selection=sel, navigation=nav,
                      order=order, legs=legs, start=start_local, timings=timings, tour=tour,
                      notes=fp.notes + notes, drivable=drivable, requirements=req)


def _requirements(fp, grid, vis, sel, observers, eligible, forced, config, notes):
    """Columns from two sides and registration overlap. Greedily: the selection plus the
    stations they need, or, for registration, a greedy that stays connected as it goes
    plus the columns' (the smaller plan). With an exact selector, the integer programme of
    all requirements then looks for a plan with fewer stations."""
    from .requirements import (
        Requirements,
        column_seers,
        column_views,
        connect_on,
        connected_greedy,
        overlap_graph,
        seen_from_two_sides,
    )

    req = Requirements()
    columns = _columns(fp, grid) if config.column_views else {}
    need = None if config.min_overlap is None else config.min_overlap / grid.res
    graph = None
    if need is not None:  # metres of surface in cells along it
        usable = eligible.copy()
        usable[forced] = True
        usable[sel.stations] = True
        pool = np.flatnonzero(usable)
        ov = overlap_graph(vis.matrix, pool, need).tocoo()
        n = len(observers)
        graph = sparse.csr_matrix((ov.data, (pool[ov.row], pool[ov.col])), shape=(n, n))

    def repaired(base):
        stations = [int(s) for s in base]
        cols, unmet, joins, registered = [], [], [], None
        if columns:
            cols, unmet = column_views(vis.matrix.tocsc(), stations, observers, columns,
                                       eligible)
        if graph is not None:
            joins, registered = connect_on(graph, stations + cols)
        return stations + cols + joins, cols, unmet, joins, registered

    tries = [repaired(sel.stations)]
    if graph is not None and sel.goal_masks:
        base = connected_greedy(vis.matrix, graph, sel.goal_masks, forced, eligible)
        if base is not None:
            tries.append(repaired(base))
    stations, req.added_for_columns, req.columns_unmet, req.added_for_overlap, \
        req.registered = min(tries, key=lambda t: (not t[4] if graph is not None else 0,
                                                   len(t[0])))
    req.repaired_count = len(stations)
    if list(stations) != [int(s) for s in sel.stations]:
        if len(tries) > 1 and stations == tries[1][0]:
            notes.append(f"--min-overlap: the greedy that keeps the scans joined as it goes "
                         f"needs {len(stations)} stations, against {len(tries[0][0])} for "
                         "the coverage greedy joined afterwards")
        sel.stations = _greedy_order(vis.matrix, np.array(stations, dtype=np.int64), forced)
        sel.covered = np.asarray(vis.matrix[sel.stations].sum(axis=0)).ravel() > 0
    if sel.exact_status == "with the column and overlap requirements":
        _exact_requirements(vis, sel, observers, eligible, forced, columns, graph, req,
                            config, notes)
    if config.column_views:
        seers = column_seers(vis.matrix.tocsc(), observers, columns)
        met = seen_from_two_sides(seers, sel.stations)
        req.columns_unmet = [k for k in columns if k not in met]
        notes.append(f"--column-views: {len(req.added_for_columns)} station(s) added; "
                     f"{len(met)} of {len(columns)} columns seen from two sides" + (
                         f"; not possible for {', '.join(req.columns_unmet)}"
                         if req.columns_unmet else ""))
    if need is not None:
        notes.append(f"--min-overlap {config.min_overlap}: {len(req.added_for_overlap)} "
                     "station(s) added to join the scans; " + (
                         "the overlap graph is connected" if req.registered else
                         "some stations share too little with the rest to register"))
    if len(sel.stations) > 1:
        ov = overlap_graph(vis.matrix, sel.stations, 1).tocoo()
        req.overlap_edges = [(int(sel.stations[i]), int(sel.stations[j]), float(v * grid.res))
                             for i, j, v in zip(ov.row, ov.col, ov.data, strict=True) if i < j]
    return req


def _columns(fp, grid) -> dict[str, tuple]:
    """Every controlled column: id -> (centre, its target cells)."""
    from .classes import CLASS_CODES

    keep = grid.point_class == CLASS_CODES["column"]
    if fp.controlled is not None:
        keep &= fp.controlled[grid.point_element]
    cells = grid.target_index.ravel()[grid.point_cell]
    columns = {}
    for eid in np.unique(fp.element_ids[grid.point_element[keep]]):
        members = fp.element_ids == eid
        pts = keep & members[grid.point_element] & (cells >= 0)
        c = shapely.union_all(fp.geometry[members]).centroid
        columns[str(eid)] = ((c.x, c.y), np.unique(cells[pts]))
    return columns


def _exact_requirements(vis, sel, observers, eligible, forced, columns, graph, req, config,
                        notes):
    """The integer programme of coverage, columns and registration together; its plan
    replaces the greedily repaired one when it needs fewer stations."""
    from . import exact_requirements
    from .requirements import column_seers
    from .selection import exact_time_limit

    seers = None
    if columns:
        seers = column_seers(vis.matrix.tocsc(), observers, columns)
        seers = {k: v for k, v in seers.items() if k not in req.columns_unmet}
    if not req.registered:
        graph = None  # the candidates cannot join the scans: coverage and columns only
    res = exact_requirements.solve(vis.matrix, sel.goal_masks, forced, eligible, seers, graph,
                                   len(sel.stations), exact_time_limit(config))
    asked = " and ".join(w for w, on in (("--column-views", bool(columns)),
                                         ("--min-overlap", graph is not None)) if on) \
        or "nothing more (no column, no overlap to enforce)"
    sel.exact_time_s = res.time_s
    sel.lower_bound = res.lower_bound
    sel.exact_status = f"{res.status}; coverage with {asked}, {res.rounds} round(s)"
    if res.stations is not None and len(res.stations) < len(sel.stations):
        sel.stations = _greedy_order(vis.matrix, res.stations, forced)
        sel.covered = np.asarray(vis.matrix[sel.stations].sum(axis=0)).ravel() > 0
        sel.method = "exact"
        sel.exact_count = len(res.stations)
        req.added_for_columns, req.added_for_overlap = [], []
        notes.append(f"the integer programme chose the stations for coverage with {asked} "
                     f"together: {len(res.stations)} against {req.repaired_count} by greedy "
                     "repair")
    elif res.proven:
        sel.exact_count = len(sel.stations)
    if graph is not None:
        sub = graph[sel.stations][:, sel.stations]
        req.registered = len(sel.stations) <= 1 or \
            csgraph.connected_components(sub, directed=False)[0] == 1


def given_points(fp: FloorPlan, obs, xy_world: np.ndarray, option: str) -> Candidates:
    """Candidates (or stations) a user gave, in the output CRS: they must lie on the floor."""
    xy_world = np.asarray(xy_world, dtype=float).reshape(-1, 2)
    if not len(xy_world):
        raise ScanPlanError(f"{option}: no points given")
    xy = fp.local_xy(xy_world)
    off = np.flatnonzero(~shapely.contains_xy(fp.floor, xy[:, 0], xy[:, 1]))
    if len(off):
        shown = ", ".join(f"point {i + 1} ({xy_world[i, 0]:.2f}, {xy_world[i, 1]:.2f})"
                          for i in off[:5])
        raise ScanPlanError(f"{option}: {len(off)} point(s) are not on the floor: {shown}; "
                            "check the layer's CRS or move them inside the plan")
    return Candidates(xy=xy, clearance=obs.distance(xy), n_grid=len(xy))


def _reachable(nav: Navigation, observers: np.ndarray, start: np.ndarray | None,
               eligible: np.ndarray, notes: list[str]) -> np.ndarray:
    """Keep the candidates in the start's connected part of the floor (or the largest)."""
    _, comp = csgraph.connected_components(nav.graph, directed=False)
    nodes = nav.node_at(observers)
    cc = np.where(nodes >= 0, comp[np.maximum(nodes, 0)], -1)
    if start is not None:
        main = comp[nav.node_at(start)[0]]
    else:
        vals = cc[eligible & (cc >= 0)]
        if not len(vals):
            raise ScanPlanError("no candidate is reachable by the robot; lower --robot-radius")
        main = np.bincount(vals).argmax()
    keep = eligible & (cc == main)
    dropped = int(eligible.sum() - keep.sum())
    if dropped:
        notes.append(f"--reachable-only: {dropped} candidates the robot cannot reach were left out")
    return keep


def plan_storeys(source: str, config: PlanConfig | None = None,
                 progress: Progress | None = None) -> tuple[list[PlanResult], dict[str, str]]:
    """Plan every storey of an IFC model (or ``config.storey``): the plans, and the
    storeys that could not be planned with their reasons. Fails only when none plans."""
    from .read_ifc import read_ifc

    config = (config or PlanConfig()).validate()
    storeys = read_ifc(source, config)
    results, failed = [], {}
    for fp in storeys:
        try:
            results.append(plan(fp, config, progress))
        except ScanPlanError as exc:
            if len(storeys) == 1:
                raise
            failed[str(fp.storey)] = str(exc)
    if not results:
        shown = "; ".join(f"{k}: {v}" for k, v in failed.items())
        raise ScanPlanError(f"{source}: no storey could be planned ({shown})")
    return results, failed
