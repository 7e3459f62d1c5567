"""Each algorithm run on the sample floor through processing.run, its outputs read back."""

from __future__ import annotations

import math
import shutil
from collections import Counter

import pytest
from plugin_helpers import (
    FAST,
    Recorder,
    as_layer,
    field_names,
    raster,
    raster_values,
    report,
    run,
    vector,
)
from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

CODES = set(range(10)) | {255}


@pytest.fixture(scope="module")
def route_run(sample, tmp_path_factory):
    """scanplan:route on a copy of the sample in a folder with an awkward name."""
    d = tmp_path_factory.mktemp("route") / "plan dir 'ñ' \"é\""
    d.mkdir()
    dxf = d / "étage 1.dxf"
    shutil.copyfile(sample, dxf)
    feedback = Recorder()
    results = run("scanplan:route", {
        "INPUT": str(dxf), "OUTPUT": str(d / "scan plan.gpkg"),
        "OCCUPANCY": str(d / "occupancy.tif"), "COVERAGE_MAP": str(d / "coverage.tif"),
        "REPORT": str(d / "report.json"), "PICTURE": str(d / "plan.png"), **FAST}, feedback)
    return results, report(results["REPORT"]), feedback


def test_route_writes_the_plan_geopackage(route_run):
    results, rep, _ = route_run
    stations = vector(results["STATIONS"])
    n = stations.featureCount()
    assert n == results["N_STATIONS"] == rep["n_scans"] >= 2
    assert {"scan_id", "visit_order", "new_coverage", "cumulative_coverage"} <= set(
        field_names(stations))
    assert sorted(f["visit_order"] for f in stations.getFeatures()) == list(range(1, n + 1))
    route = vector(results["ROUTE"])
    assert route.featureCount() == n - 1  # open route, no start given
    lengths = [f["length_m"] for f in route.getFeatures()]
    assert sum(lengths) == pytest.approx(results["ROUTE_LENGTH"], rel=1e-6)
    for f in route.getFeatures():  # the attribute is the drawn, drivable path's length
        assert f.geometry().length() == pytest.approx(f["length_m"], rel=1e-6)
    assert vector(results["CANDIDATES"]).featureCount() == rep["n_candidates"]
    assert vector(results["TARGETS"]).featureCount() == rep["n_targets"]
    assert results["OUTPUT"].endswith("scan plan.gpkg")


def test_route_reaches_the_coverage_target(route_run):
    results, rep, _ = route_run
    assert results["COVERAGE_ACHIEVED"] >= 0.9
    assert results["COVERAGE_ACHIEVED"] == pytest.approx(rep["coverage"]["all"])
    # the last station's cumulative coverage is the plan's coverage
    stations = sorted(vector(results["STATIONS"]).getFeatures(), key=lambda f: f["visit_order"])
    assert max(f["cumulative_coverage"] for f in stations) == pytest.approx(
        rep["coverage"]["all"])


def test_coverage_raster_agrees_with_the_targets_layer(route_run):
    results, rep, _ = route_run
    cov = raster(results["COVERAGE_MAP"])
    values = raster_values(cov)
    nodata = cov.dataProvider().sourceNoDataValue(1)
    seen = sum(1 for v in values if v != nodata and v >= 1)
    targets = sum(1 for v in values if v != nodata)
    covered = sum(1 for f in vector(results["TARGETS"]).getFeatures() if f["covered"])
    assert targets == rep["n_targets"]
    assert seen == covered
    assert seen / targets == pytest.approx(rep["coverage_of_all_targets"])


def test_occupancy_raster_of_the_route(route_run):
    results, _, _ = route_run
    occ = raster(results["OCCUPANCY"])
    values = Counter(raster_values(occ))
    assert set(values) <= CODES
    assert values[1] > 0 and values[0] > values[1]  # walls, and more free floor than walls
    assert occ.extent() == raster(results["COVERAGE_MAP"]).extent()
    assert occ.rasterUnitsPerPixelX() == pytest.approx(0.05)


def test_route_reports_progress_and_the_command(route_run):
    results, _, feedback = route_run
    assert feedback.progress and feedback.progress[-1] == pytest.approx(100.0)
    assert feedback.progress == sorted(feedback.progress)  # the bar never runs backwards
    assert any(t.startswith("scanplan: visibility") for t in feedback.texts)
    assert any(i.startswith("selection:") for i in feedback.infos)
    assert len(feedback.commands) == 1 and "--progress-json" in feedback.commands[0]
    assert "étage 1.dxf" in feedback.commands[0]


def test_a_drawing_without_crs_gives_outputs_without_crs(route_run):
    results, _, _ = route_run
    crs = vector(results["STATIONS"]).crs()  # GeoPackage's "Undefined SRS" or none at all
    assert not crs.isValid() or (crs.authid() == "" and "Undefined" in crs.toWkt())


def test_a_drawing_placed_on_the_map(sample, tmp_path):
    results = run("scanplan:route", {
        "INPUT": str(sample), "CRS": "EPSG:25829", "ORIGIN": "530000,4700000",
        "ROTATION": 0, "OUTPUT": str(tmp_path / "p.gpkg"),
        "COVERAGE_MAP": str(tmp_path / "c.tif"), **FAST})
    stations = vector(results["STATIONS"])
    assert stations.crs().authid() == "EPSG:25829"
    assert raster(results["COVERAGE_MAP"]).crs().authid() == "EPSG:25829"
    box = stations.extent()
    assert 530000 < box.xMinimum() < box.xMaximum() < 530030
    assert 4700000 < box.yMinimum() < box.yMaximum() < 4700020


# ----------------------------------------------------------------- the five steps --------
def test_occupancy(sample, tmp_path):
    results = run("scanplan:occupancy", {"INPUT": str(sample), "RESOLUTION": 0.1,
                                         "STEP": 0.05, "OUTPUT": str(tmp_path / "occ.tif")})
    occ = raster(results["OUTPUT"])
    assert occ.rasterUnitsPerPixelX() == pytest.approx(0.1)  # the parameter reached it
    values = Counter(raster_values(occ))
    assert set(values) <= CODES
    assert values[1] > 0 and values[2] > 0 and values[3] > 0  # walls, columns, doors
    assert occ.dataProvider().sourceNoDataValue(1) == 255


@pytest.fixture(scope="module")
def candidates_run(sample, tmp_path_factory):
    d = tmp_path_factory.mktemp("candidates")
    return run("scanplan:candidates", {"INPUT": str(sample), "GRID_SPACING": 1.0,
                                       "OUTPUT": str(d / "cand.gpkg")})


def test_candidates(candidates_run, sample, tmp_path):
    layer = as_layer(candidates_run["OUTPUT"])
    n = layer.featureCount()
    assert n == candidates_run["N_CANDIDATES"] > 50
    assert {"candidate_id", "n_visible", "clearance_m"} <= set(field_names(layer))
    assert min(f["clearance_m"] for f in layer.getFeatures()) >= 0.5 - 1e-6  # 0.3 + 0.2
    finer = run("scanplan:candidates", {"INPUT": str(sample), "GRID_SPACING": 0.5,
                                        "OUTPUT": "TEMPORARY_OUTPUT"})
    # about 4x for half the spacing (more near walls, where a finer grid fits in)
    assert 3.0 < as_layer(finer["OUTPUT"]).featureCount() / n < 6.5


def test_viewshed(sample, tmp_path):
    observers = QgsVectorLayer("Point", "observers", "memory")
    feats = []
    for x, y in ((4.0, 9.5), (12.0, 7.0), (20.0, 4.0)):
        f = QgsFeature()
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(x, y)))
        feats.append(f)
    observers.dataProvider().addFeatures(feats)
    near = run("scanplan:viewshed", {"INPUT": str(sample), "OBSERVERS": observers,
                                     "MAX_RANGE": 2.0, "OUTPUT": str(tmp_path / "v2.tif")})
    far = run("scanplan:viewshed", {"INPUT": str(sample), "OBSERVERS": observers,
                                    "MAX_RANGE": 5.0, "OUTPUT": str(tmp_path / "v5.tif")})
    for res in (near, far):
        assert res["N_OBSERVERS"] == 3
        assert raster(res["OUTPUT"]).bandCount() == 3
    for band in (1, 2, 3):
        n2 = Counter(raster_values(raster(near["OUTPUT"]), band))
        n5 = Counter(raster_values(raster(far["OUTPUT"]), band))
        assert set(n5) <= {0, 1, 255}
        assert 0 < n2[1] < n5[1]  # a longer range sees more
        # a 2 m range sees at most the disc's area (0.05 m cells)
        assert n2[1] * 0.05 ** 2 <= math.pi * 2.0 ** 2 * 1.05


@pytest.fixture(scope="module")
def select_run(sample, candidates_run, tmp_path_factory):
    d = tmp_path_factory.mktemp("select")
    return run("scanplan:select", {
        "INPUT": str(sample), "CANDIDATES": candidates_run["OUTPUT"], "COVERAGE": 0.8,
        "OUTPUT": str(d / "stations.gpkg"), "TARGETS": str(d / "targets.gpkg"),
        "COVERAGE_MAP": str(d / "coverage.tif"), "REPORT": str(d / "report.json"), **FAST})


def test_select(select_run, candidates_run):
    stations = as_layer(select_run["OUTPUT"])
    n = stations.featureCount()
    assert n == select_run["N_STATIONS"] >= 2
    assert select_run["COVERAGE_ACHIEVED"] >= 0.8
    assert report(select_run["REPORT"])["coverage"]["target"] == 0.8
    candidates = {(round(f.geometry().asPoint().x(), 6), round(f.geometry().asPoint().y(), 6))
                  for f in as_layer(candidates_run["OUTPUT"]).getFeatures()}
    for f in stations.getFeatures():  # stations are chosen among the given points
        p = f.geometry().asPoint()
        assert (round(p.x(), 6), round(p.y(), 6)) in candidates
    assert as_layer(select_run["TARGETS"]).featureCount() > 1000
    assert raster(select_run["COVERAGE_MAP"]).bandCount() == 1


def test_tour(sample, select_run, tmp_path):
    results = run("scanplan:tour", {
        "INPUT": str(sample), "STATIONS": select_run["OUTPUT"],
        "OUTPUT": str(tmp_path / "route.gpkg"),
        "ORDERED_STATIONS": str(tmp_path / "ordered.gpkg"), **FAST})
    stations = as_layer(results["ORDERED_STATIONS"])
    n = stations.featureCount()
    assert n == select_run["N_STATIONS"]
    by_scan = {f["scan_id"]: f.geometry().asPoint() for f in stations.getFeatures()}
    assert sorted(f["visit_order"] for f in stations.getFeatures()) == list(range(1, n + 1))
    route = as_layer(results["OUTPUT"])
    assert route.featureCount() == n - 1
    total = 0.0
    for leg in route.getFeatures():
        line = leg.geometry().asPolyline() or leg.geometry().asMultiPolyline()[0]
        assert line[0].distance(by_scan[leg["from_scan"]]) < 0.11  # one navigation cell
        assert line[-1].distance(by_scan[leg["to_scan"]]) < 0.11
        total += leg.geometry().length()
    assert total == pytest.approx(results["ROUTE_LENGTH"], rel=1e-6)


def test_route_with_the_scan_quality_options(sample, tmp_path):
    """Incidence limit, per-class targets, columns from two sides and registration
    overlap, all from the dialog's parameters: the report shows each one met."""
    results = run("scanplan:route", {
        "INPUT": str(sample), "OUTPUT": str(tmp_path / "plan.gpkg"),
        "REPORT": str(tmp_path / "report.json"), "MAX_INCIDENCE": 60, "MIN_OVERLAP": 1.5,
        "COLUMN_VIEWS": True, "COVERAGE_BY_CLASS": "wall=0.85; column=0.6", **FAST})
    rep = report(results["REPORT"])
    cfg = rep["config"]
    assert (cfg["max_incidence"], cfg["min_overlap"], cfg["column_views"]) == (60, 1.5, True)
    assert rep["coverage"]["by_class"]["wall"] >= 0.85
    assert rep["coverage"]["by_class"]["column"] >= 0.6
    assert rep["coverage"]["target_cells_by_reason"]["too oblique"] > 0
    req = rep["requirements"]
    assert req["overlap"]["connected"] is True and req["column_views"]["columns_unmet"] == []
    n = results["N_STATIONS"]
    linked = [e for e in req["overlap"]["edges"] if e[2] >= 1.5]
    assert {s for e in linked for s in e[:2]} == set(range(1, n + 1))  # everyone shares


def test_select_with_the_requirements_exactly(sample, candidates_run, tmp_path):
    """scanplan:select hands columns and overlap to the exact selector, under its time
    limit."""
    results = run("scanplan:select", {
        "INPUT": str(sample), "CANDIDATES": candidates_run["OUTPUT"], "COVERAGE": 0.8,
        "OUTPUT": str(tmp_path / "stations.gpkg"), "REPORT": str(tmp_path / "report.json"),
        "COLUMN_VIEWS": True, "MIN_OVERLAP": 1.0, "SELECTOR": "exact", "TIME_LIMIT": 5,
        "SEED": 1})
    sel = report(results["REPORT"])["selection"]
    assert "--column-views and --min-overlap" in sel["exact_status"]
    assert sel["exact_time_s"] <= 5 + 2  # rounds stop at the limit
    assert sel["lower_bound"] is not None and sel["lower_bound"] <= results["N_STATIONS"]
