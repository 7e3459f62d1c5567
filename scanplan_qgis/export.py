"""Write a plan: plan.gpkg, occupancy.tif, coverage.tif, report.json, plan.png.

Everything goes into a temporary folder beside OUTDIR that is renamed into place only when
complete, so a failure never leaves a half-written plan.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import shapely
from rasterio.transform import Affine

from .classes import CLASS_CODES, CLASSES, FREE_CODE, OUTSIDE_CODE
from .curve import coverage_curve_by_class, draw_curve
from .elements import element_coverage
from .errors import ScanPlanError
from .fieldsheet import write_fieldsheet
from .limits import REASONS, coverage_limits
from .limits import summary as limits_summary
from .pipeline import PlanResult
from .selection import coverage_curve

COVERAGE_NODATA = 65535


def write_plan(result: PlanResult, outdir: str | os.PathLike, progress=None) -> dict:
    """Write every output of one plan into ``outdir`` atomically; return the report."""
    return write_plans([result], outdir)


def write_plans(results: list[PlanResult], outdir: str | os.PathLike,
                failed: dict[str, str] | None = None) -> dict:
    """Write one plan, or one per storey (IFC), into ``outdir`` atomically.

    Storeys share one plan.gpkg whose layers carry a ``storey`` field; their rasters and
    pictures are ``occupancy_<storey>.tif``, ``coverage_<storey>.tif``,
    ``plan_<storey>.png``; ``failed`` storeys (name -> error) are reported, not written.
    """
    t0 = time.perf_counter()
    out = Path(outdir).resolve()
    parent = out.parent
    if out.exists() and not out.is_dir():
        raise ScanPlanError(f"-o {outdir}: exists and is not a folder; choose a folder")
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=parent))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)  # mkdtemp's 0700 would stay on the renamed folder
    except OSError as exc:
        raise ScanPlanError(f"-o {outdir}: cannot write there ({exc.strerror}); choose a "
                            "writable folder") from None
    try:
        from .drawing import draw_plan

        storeyed = any(r.plan.storey is not None for r in results)
        reports, outputs = [], ["plan.gpkg", "report.json"]
        for result in results:
            suffix = f"_{_safe(result.plan.storey)}" if storeyed else ""
            t1 = time.perf_counter()
            elements = element_coverage(result)
            reasons = coverage_limits(result)
            report = build_report(result, elements, reasons)
            write_gpkg(result, tmp / "plan.gpkg", elements, reasons)
            names = [f"occupancy{suffix}.tif", f"coverage{suffix}.tif", f"plan{suffix}.png",
                     f"coverage_curve{suffix}.png", f"fieldsheet{suffix}.html"]
            write_rasters(result, tmp, *names[:2])
            title = (f"{os.path.basename(result.plan.source)} — storey {result.plan.storey}"
                     if storeyed else os.path.basename(result.plan.source))
            draw_plan(result, tmp / names[2], elements=elements, title=title)
            curve = coverage_curve_by_class(result)
            report["coverage_curve"] = curve
            draw_curve(curve, tmp / names[3], f"Coverage per station — {title}")
            write_fieldsheet(result, report, elements, tmp / names[2], tmp / names[3],
                             tmp / names[4])
            report["timings_s"]["export"] = time.perf_counter() - t1
            report["outputs"] = {n: str(out / n) for n in ["plan.gpkg", *names]}
            outputs += names
            reports.append(report)
        report = reports[0] if not storeyed else _storeys_report(reports, failed or {})
        report["outputs"] = {n: str(out / n) for n in outputs}
        report["timings_s"]["export"] = time.perf_counter() - t0
        (tmp / "report.json").write_text(json.dumps(report, indent=2, default=_json))
        _move_into_place(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return report


def _safe(name: str | None) -> str:
    """A storey's name as a file-name part."""
    import re

    return re.sub(r"[^\w.-]+", "_", str(name)).strip("_") or "storey"


def _storeys_report(reports: list[dict], failed: dict[str, str]) -> dict:
    """Totals over the storeys, and each storey's own summary under ``storeys``."""
    first = reports[0]
    weights = [r["n_coverable"] for r in reports]
    total_w = max(1, sum(weights))
    by_class: dict[str, float] = {}
    for c in {c for r in reports for c in r["coverage"]["by_class"]}:
        num = den = 0.0
        for r in reports:
            if c in r["coverage"]["by_class"]:
                n = r["n_coverable_by_class"][c]
                num += r["coverage"]["by_class"][c] * n
                den += n
        by_class[c] = num / den if den else 0.0
    timings: dict[str, float] = {}
    for r in reports:
        for k, v in r["timings_s"].items():
            timings[k] = timings.get(k, 0.0) + v
    keys = ("coverage", "coverage_of_all_targets", "n_candidates", "n_scans",
            "route_length_m", "n_targets", "n_coverable", "selection", "route", "floor",
            "elements_below_threshold", "notes", "outputs")
    return {
        "input": first["input"], "crs": first["crs"], "units": first["units"],
        "coverage": {"all": sum(r["coverage"]["all"] * w for r, w in zip(reports, weights,
                                                                         strict=True)) / total_w,
                     "by_class": by_class, "target": first["coverage"]["target"],
                     "of": first["coverage"]["of"],
                     "by_element": {k: v for r in reports
                                    for k, v in r["coverage"]["by_element"].items()}},
        "coverage_of_all_targets": sum(r["coverage_of_all_targets"] * r["n_targets"]
                                       for r in reports) / max(1, sum(r["n_targets"]
                                                                      for r in reports)),
        "n_candidates": sum(r["n_candidates"] for r in reports),
        "n_scans": sum(r["n_scans"] for r in reports),
        "n_scans_greedy": sum(r["n_scans_greedy"] for r in reports),
        "n_door_stations": sum(r["n_door_stations"] for r in reports),
        "n_targets": sum(r["n_targets"] for r in reports),
        "n_coverable": sum(r["n_coverable"] for r in reports),
        "route_length_m": sum(r["route_length_m"] for r in reports),
        "route": {"legs_m": [x for r in reports for x in r["route"]["legs_m"]]},
        "elements_below_threshold": [dict(e, storey=r["storey"]) for r in reports
                                     for e in r["elements_below_threshold"]],
        "storeys": {r["storey"]: {k: r[k] for k in keys if k in r} for r in reports}
        | {name: {"error": msg} for name, msg in failed.items()},
        "timings_s": timings, "config": first["config"],
        "mapped_layers": first["mapped_layers"],
        "unmapped_layers": sorted({u for r in reports for u in r["unmapped_layers"]}),
        "notes": [f"storey {r['storey']}: {n}" for r in reports for n in r["notes"]]
        + [f"storey {name}: not planned: {msg}" for name, msg in failed.items()],
    }


def _move_into_place(tmp: Path, out: Path) -> None:
    if not out.exists():
        os.replace(tmp, out)
        return
    for name in os.listdir(tmp):  # an existing plan folder: replace our files only
        os.replace(tmp / name, out / name)
    tmp.rmdir()


def _json(v):
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.ndarray):
        return v.tolist()
    raise TypeError(type(v).__name__)


def _class_counts(matrix, rows, target_class, classes) -> dict[str, np.ndarray]:
    """Visible target cells per class for each row."""
    sub = matrix[rows].tocsr()
    out = {}
    for c in classes:
        col = (target_class == CLASS_CODES[c]).astype(np.int64)
        out[c] = np.asarray(sub @ col).ravel().astype(np.int64)
    return out


def station_table(result: PlanResult) -> dict[str, np.ndarray]:
    """One row per station, in visiting order."""
    sel, vis, fp = result.selection, result.visibility, result.plan
    order = result.order
    rank = {int(s): k + 1 for k, s in enumerate(sel.stations)}
    cum = coverage_curve(vis.matrix, order, sel.basis)
    new = np.diff(np.r_[0.0, cum])
    xy = fp.world_xy(result.observers[order])
    table = {
        "scan_id": np.array([rank[int(s)] for s in order], dtype=np.int64),
        "visit_order": np.arange(1, len(order) + 1, dtype=np.int64),
        "x": xy[:, 0], "y": xy[:, 1],
        "new_coverage": new, "cumulative_coverage": cum,
        "kind": np.array([result.station_kind(int(s)) for s in order], dtype=object),
        "n_visible": np.diff(vis.matrix.indptr)[order].astype(np.int64),
    }
    for c, v in _class_counts(vis.matrix, order, result.grid.target_class,
                              result.config.targets).items():
        table[f"n_{c}"] = v
    return table


def build_report(result: PlanResult, elements=None, reasons=None) -> dict:
    sel, grid, cfg, fp = result.selection, result.grid, result.config, result.plan
    if elements is None:
        elements = element_coverage(result)
    if reasons is None:
        reasons = coverage_limits(result)
    by_class, all_by_class = {}, {}
    for c in cfg.targets:
        m = grid.target_class == CLASS_CODES[c]
        if m.any():
            cov = sel.coverable & m
            by_class[c] = float((sel.covered & cov).sum() / cov.sum()) if cov.any() else 0.0
            all_by_class[c] = float((sel.covered & m).sum() / m.sum())
    table = station_table(result)
    seen_by = np.asarray(result.visibility.matrix[sel.stations].sum(axis=0)).ravel()
    return {
        "input": fp.source,
        "crs": fp.crs,
        "units": fp.units,
        "coverage": {"all": sel.coverage, "by_class": by_class,
                     "of_all_targets_by_class": all_by_class,
                     "target": cfg.coverage, "of": cfg.coverage_of,
                     "target_by_class": dict(cfg.coverage_by_class),
                     "goals": [{"name": n, "cells": g, "of": b} for n, g, b in sel.goals],
                     "by_element": {e.element_id: e.covered_fraction for e in elements},
                     "target_cells_by_reason": limits_summary(reasons)},
        "elements_below_threshold": [
            {"element_id": e.element_id, "class": e.cls, "type": e.layer, "name": e.name,
             "covered_fraction": e.covered_fraction}
            for e in elements if e.covered_fraction < cfg.element_threshold],
        "storey": fp.storey,
        "requirements": _requirements_report(result),
        "coverage_of_all_targets": float(sel.covered.sum() / max(1, grid.n_targets)),
        "n_candidates": result.n_candidates,
        "n_grid_points": result.candidates.n_grid,
        "n_scans": int(len(sel.stations)),
        "n_scans_greedy": int(sel.greedy_count),
        "selection": {
            "method": sel.method, "greedy": int(sel.greedy_count),
            "greedy_backtracked": sel.backtracked_count, "exact": sel.exact_count,
            "lower_bound": sel.lower_bound, "gap": sel.gap, "exact_status": sel.exact_status,
            "exact_time_s": sel.exact_time_s},
        "n_door_stations": int(sum(result.station_kind(int(s)) == "door" for s in sel.stations)),
        "n_targets": int(grid.n_targets),
        "n_coverable": int(sel.coverable.sum()),
        "n_coverable_by_class": {c: int((sel.coverable & (grid.target_class == CLASS_CODES[c]))
                                        .sum()) for c in cfg.targets},
        "n_uncovered_coverable": int((sel.coverable & ~sel.covered).sum()),
        "targets_seen_twice_or_more": int((seen_by >= 2).sum()),
        "route_length_m": result.route_length,
        "route": {
            "start": None if result.start is None else fp.world_xy(result.start)[0].tolist(),
            "visit_order": table["scan_id"].tolist(),
            "legs_m": [g.length for g in result.legs],
            "method": result.tour.method if result.tour else None,
            "graph_length_m": result.tour.length if result.tour else None,
            "optimum_m": result.tour.optimum if result.tour else None,
            "lower_bound_m": result.tour.bound if result.tour else None,
            "gap": result.tour.gap if result.tour else None,
            "not_drivable_legs": [i + 1 for i, d in enumerate(result.drivable) if not d],
        },
        "floor": {"inferred": fp.floor_inferred, "area_m2": float(fp.floor.area),
                  "rooms": len(fp.rooms), "door_openings": len(fp.openings)},
        "stations": [
            {k: (v[i].item() if hasattr(v[i], "item") else v[i]) for k, v in table.items()}
            for i in range(len(table["scan_id"]))
        ],
        "elements": fp.counts(),
        "floor_area_m2": float(fp.floor.area),
        "visibility": {"rays_per_station": result.visibility.n_rays,
                       "sightlines": int(result.visibility.matrix.nnz)},
        "grid": {"cells": list(grid.shape[::-1]), "resolution_m": grid.res},
        "timings_s": dict(result.timings),
        "config": cfg.to_dict(),
        "mapped_layers": fp.mapped_layers,
        "unmapped_layers": sorted(fp.unmapped_layers),
        "notes": result.notes,
    }


def _requirements_report(result: PlanResult) -> dict:
    req = result.requirements
    if req is None:
        return {}
    rank = {int(s): k + 1 for k, s in enumerate(result.selection.stations)}
    return {
        "greedy_repaired_count": req.repaired_count,
        "column_views": {"asked": result.config.column_views,
                         "added_stations": [rank[s] for s in req.added_for_columns],
                         "columns_unmet": req.columns_unmet},
        "overlap": {"min_overlap_m": result.config.min_overlap,
                    "added_stations": [rank[s] for s in req.added_for_overlap],
                    "connected": req.registered,
                    "edges": [[rank[a], rank[b], round(m, 3)] for a, b, m in req.overlap_edges
                              if a in rank and b in rank]},
    }


def _cell_elements(fp, grid) -> dict[str, np.ndarray]:
    """The element each target cell belongs to (its first target point's): global_id (DXF
    handle or IFC GlobalId), ifc_type (or DXF layer) and name."""
    cell_of_point = grid.target_index.ravel()[grid.point_cell]
    first = np.full(grid.n_targets, -1, dtype=np.int64)
    has = np.flatnonzero(cell_of_point >= 0)[::-1]  # reversed: the first point wins
    first[cell_of_point[has]] = has
    elem = grid.point_element[np.maximum(first, 0)]
    ids = fp.element_ids[elem].astype(object)
    info = [fp.element_info.get(str(i), {}) for i in ids]
    return {"global_id": ids,
            "ifc_type": np.array([x.get("type", str(fp.layers[e])) for x, e in
                                  zip(info, elem, strict=True)], dtype=object),
            "name": np.array([x.get("name", "") for x in info], dtype=object)}


def _frame(names: dict, geoms, crs, storey: str | None = None):
    import geopandas as gpd

    frame = gpd.GeoDataFrame(names, geometry=list(geoms), crs=crs)
    if storey is not None:  # IFC: every layer says which storey it belongs to
        frame.insert(0, "storey", storey)
    return frame


def _write_layer(frame, path: Path, layer: str) -> None:
    with warnings.catch_warnings():  # a local drawing has no CRS, and that is no news
        warnings.filterwarnings("ignore", message=".*crs.*was not provided")
        # storeys append to the layers the first storey made
        # GeoPackage 1.3: QGIS 3.22's GDAL 3.6 warns on every open of a 1.4 file
        append = path.exists() and layer in _layers(path)
        frame.to_file(path, layer=layer, driver="GPKG", mode="a" if append else "w",
                      **({} if path.exists() else {"dataset_options": {"VERSION": "1.3"}}))


def _layers(path: Path) -> set[str]:
    import pyogrio

    return {str(name) for name, _ in pyogrio.list_layers(path)}


def write_gpkg(result: PlanResult, path: Path, elements=None, reasons=None) -> None:
    fp, sel, vis, grid = result.plan, result.selection, result.visibility, result.grid
    if elements is None:
        elements = element_coverage(result)
    if reasons is None:
        reasons = coverage_limits(result)
    crs = fp.crs
    table = station_table(result)
    pts = shapely.points(np.column_stack([table["x"], table["y"]]))
    _write_layer(_frame(table, pts, crs, fp.storey), path, "scan_positions")

    if result.routed and result.legs:  # a selection alone, or one station, has no route
        stops = list(table["scan_id"])
        starts = [0] + stops[:-1] if result.start is not None else stops[:-1]
        ends = stops if result.start is not None else stops[1:]
        route = {"leg": np.arange(1, len(result.legs) + 1, dtype=np.int64),
                 "from_scan": np.array(starts, dtype=np.int64),
                 "to_scan": np.array(ends, dtype=np.int64),
                 "length_m": np.array([g.length for g in result.legs], dtype=float),
                 "drivable": np.array(result.drivable or [True] * len(result.legs))}
        legs = fp.world_geometry(np.array(result.legs, dtype=object))
        _write_layer(_frame(route, legs, crs, fp.storey), path, "route")

    n = result.n_candidates
    cand = {"candidate_id": np.arange(1, n + 1, dtype=np.int64),
            "n_visible": np.diff(vis.matrix.indptr)[:n].astype(np.int64),
            "clearance_m": result.candidates.clearance,
            "selected": np.isin(np.arange(n), sel.stations)}
    for c, v in _class_counts(vis.matrix, np.arange(n), grid.target_class,
                              result.config.targets).items():
        cand[f"n_{c}"] = v
    _write_layer(_frame(cand, shapely.points(fp.world_xy(result.candidates.xy)), crs, fp.storey), path,
                 "candidates")

    seen_by = np.asarray(vis.matrix[sel.stations].sum(axis=0)).ravel().astype(np.int64)
    names = {CLASS_CODES[c]: c for c in CLASSES}
    targets = {"class": np.array([names[int(k)] for k in grid.target_class], dtype=object),
               "seen_by": seen_by, "covered": seen_by > 0, "coverable": sel.coverable,
               "limit": np.array([REASONS[int(k)] for k in reasons], dtype=object),
               "n_candidates": np.asarray(vis.matrix.sum(axis=0)).ravel().astype(np.int64)}
    targets.update(_cell_elements(fp, grid))
    _write_layer(_frame(targets, shapely.points(fp.world_xy(grid.cell_centres(
        grid.target_cells))), crs, fp.storey), path, "targets")

    if elements:
        table = {"global_id": [e.element_id for e in elements],
                 "class": [e.cls for e in elements],
                 "ifc_type": [e.layer for e in elements], "name": [e.name for e in elements],
                 "n_cells": np.array([e.n_cells for e in elements], dtype=np.int64),
                 "covered_fraction": np.array([e.covered_fraction for e in elements]),
                 "covered_fraction_all": np.array([e.covered_fraction_all for e in elements]),
                 "seen_by": [",".join(map(str, e.seen_by)) for e in elements]}
        geoms = fp.world_geometry(np.array([e.geometry for e in elements], dtype=object))
        _write_layer(_frame(table, geoms, crs, fp.storey), path, "elements")


def write_rasters(result: PlanResult, folder: Path, occupancy: str = "occupancy.tif",
                  coverage: str = "coverage.tif") -> None:
    import rasterio

    grid, fp = result.grid, result.plan
    transform = grid_transform(fp, grid)
    _occupancy_tif(grid, fp, transform, folder / occupancy)
    profile = {"driver": "GTiff", "height": grid.shape[0], "width": grid.shape[1], "count": 1,
               "transform": transform, "crs": fp.crs, "compress": "deflate"}
    seen_by = np.asarray(result.visibility.matrix[result.selection.stations].sum(axis=0)).ravel()
    cov = np.full(grid.shape[0] * grid.shape[1], COVERAGE_NODATA, dtype=np.uint16)
    cov[grid.target_cells] = np.minimum(seen_by, COVERAGE_NODATA - 1)
    with rasterio.open(folder / coverage, "w", dtype="uint16", nodata=COVERAGE_NODATA,
                       **profile) as dst:
        dst.write(cov.reshape(grid.shape)[::-1], 1)
        dst.set_band_description(1, "stations that see the target cell")


def _atomic_file(path: str | os.PathLike, write) -> Path:
    """Write one file through a temporary sibling renamed into place."""
    out = Path(path).resolve()
    if out.is_dir():
        raise ScanPlanError(f"-o {path}: is a folder; give a file name")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{out.stem}.", suffix=out.suffix, dir=out.parent)
        os.close(fd)
        os.unlink(tmp)  # the writer creates it; GDAL drivers refuse an existing empty file
    except OSError as exc:
        raise ScanPlanError(f"-o {path}: cannot write there ({exc.strerror})") from None
    try:
        write(Path(tmp))
        os.replace(tmp, out)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return out


def _occupancy_tif(grid, fp, transform, path: Path) -> None:
    import rasterio

    profile = {"driver": "GTiff", "height": grid.shape[0], "width": grid.shape[1], "count": 1,
               "transform": transform, "crs": fp.crs, "compress": "deflate"}
    with rasterio.open(path, "w", dtype="uint8", nodata=OUTSIDE_CODE, **profile) as dst:
        dst.write(grid.occupancy_codes()[::-1], 1)
        table = {f"CODE_{CLASS_CODES[c]}": c for c in CLASSES}
        table[f"CODE_{FREE_CODE}"] = "free"
        table[f"CODE_{OUTSIDE_CODE}"] = "outside"
        dst.update_tags(**table, SCANPLAN_CODES=json.dumps(
            {str(CLASS_CODES[c]): c for c in CLASSES} | {"0": "free", "255": "outside"}))
        dst.set_band_description(1, "element class code")


def grid_transform(fp, grid) -> Affine:
    a, b, d, e, xo, yo = fp.to_world
    return Affine(a, b, xo, d, e, yo) * grid.local_transform()


def write_occupancy(fp, grid, path) -> Path:
    """occupancy.tif alone (scanplan occupancy)."""
    return _atomic_file(path, lambda p: _occupancy_tif(grid, fp, grid_transform(fp, grid), p))


def write_candidates(fp, grid, cands, vis, targets, path) -> Path:
    """The candidates layer alone (scanplan candidates)."""
    n = len(cands)
    table = {"candidate_id": np.arange(1, n + 1, dtype=np.int64),
             "n_visible": np.diff(vis.matrix.indptr)[:n].astype(np.int64),
             "clearance_m": cands.clearance}
    for c, v in _class_counts(vis.matrix, np.arange(n), grid.target_class, targets).items():
        table[f"n_{c}"] = v
    frame = _frame(table, shapely.points(fp.world_xy(cands.xy)), fp.crs)
    return _atomic_file(path, lambda p: _write_layer(frame, p, "candidates"))


def write_viewshed(fp, grid, sheds: np.ndarray, path) -> Path:
    """One band per observer: 1 seen, 0 not seen, 255 outside the plan."""
    import rasterio

    def write(p: Path) -> None:
        outside = (grid.labels == 0) & ~grid.inside
        with rasterio.open(p, "w", driver="GTiff", height=grid.shape[0], width=grid.shape[1],
                           count=len(sheds), dtype="uint8", nodata=OUTSIDE_CODE,
                           transform=grid_transform(fp, grid), crs=fp.crs,
                           compress="deflate") as dst:
            for i, band in enumerate(sheds, start=1):
                b = band.copy()
                b[outside & (b == 0)] = OUTSIDE_CODE
                dst.write(b[::-1], i)
                dst.set_band_description(i, f"observer {i}")

    return _atomic_file(path, write)


#: layer names of an exported floor plan: the plural of each class, as the readers know
CLASS_LAYERS = {"wall": "walls", "column": "columns", "door": "doors", "window": "windows",
                "stair": "stairs", "beam": "beams", "obstacle": "obstacles",
                "floor": "floor", "room": "rooms"}


def write_floor_layers(plans, path) -> tuple[Path, dict[str, int]]:
    """Floor plans (one per storey) as a GeoPackage with one layer per class, in the
    output CRS: what the vector reader takes back as one layer per class."""
    counts: dict[str, int] = {}

    def write(p: Path) -> None:
        for fp in plans:
            parts = {c: ([], []) for c in CLASS_LAYERS}
            for g, c, eid in zip(fp.geometry, fp.classes, fp.element_ids, strict=True):
                parts[c][0].append(g)
                parts[c][1].append(eid)
            parts["floor"][0].extend(shapely.get_parts(fp.floor))
            parts["floor"][1].extend(["floor"] * len(shapely.get_parts(fp.floor)))
            parts["room"][0].extend(fp.rooms)
            parts["room"][1].extend([fp.room_id(i) for i in range(len(fp.rooms))])
            for c, (geoms, ids) in parts.items():
                if not geoms:
                    continue
                info = [fp.element_info.get(str(i), {}) for i in ids]
                table = {"global_id": [str(i) for i in ids],
                         "ifc_type": [x.get("type", "") for x in info],
                         "name": [x.get("name", "") for x in info]}
                frame = _frame(table, fp.world_geometry(np.array(geoms, dtype=object)),
                               fp.crs, fp.storey)
                _write_layer(frame, p, CLASS_LAYERS[c])
                counts[CLASS_LAYERS[c]] = counts.get(CLASS_LAYERS[c], 0) + len(geoms)

    return _atomic_file(path, write), counts
