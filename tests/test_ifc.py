"""The IFC reader on small models the tests write with ifcopenshell's API, and on the two
real models in ../shared/data (skipped, with the reason, where it is absent).

Every shape of the small models is a box (see ifc_models.py), so each section is a set of
rectangles known by hand. Coordinates are checked in the model's own frame through
``world_geometry``/``world_xy`` (with no georeferencing that is the IFC world, in metres).
"""

from __future__ import annotations

import math

import geopandas as gpd
import ifcopenshell.api.root
import ifcopenshell.api.spatial
import numpy as np
import pytest
import shapely
from helpers import SHARED
from ifc_models import Model, box_room

from scanplan_qgis.config import PlanConfig
from scanplan_qgis.errors import ScanPlanError
from scanplan_qgis.read_ifc import read_ifc
from scanplan_qgis.readers import read_plan

EPS = 1e-6


def _rect(x0, y0, x1, y1):
    return shapely.box(x0, y0, x1, y1)


def _same(a, b, tol=EPS) -> bool:
    return a.symmetric_difference(b).area <= tol


def _by_name(plan, name):
    """World geometries of the element called ``name``."""
    gids = [g for g, info in plan.element_info.items() if info["name"] == name]
    assert len(gids) == 1, (name, plan.element_info)
    mask = plan.element_ids == gids[0]
    return list(plan.world_geometry(plan.geometry[mask])), plan.classes[mask], gids[0]


@pytest.fixture
def box(tmp_path):
    """One storey 'EG' at 0 m: the 5 x 4 m room with a door and a column."""
    m = Model()
    st = m.storey("EG", 0.0)
    els = box_room(m, st)
    return m.write(tmp_path / "box.ifc"), els


# --- sections ---------------------------------------------------------------------------


def test_box_room_sections(box):
    path, els = box
    plans = read_ifc(path, PlanConfig())
    assert len(plans) == 1
    p = plans[0]
    assert p.storey == "EG" and p.units == "m" and p.crs is None and p.controlled is None
    # the south wall is cut by the door opening at x = 2.0 .. 2.9: two 0.2 m strips
    south, cls, gid = _by_name(p, "south")
    assert set(cls) == {"wall"} and gid == els["south"].GlobalId
    assert len(south) == 2
    assert _same(shapely.union_all(south), _rect(0, 0, 2.0, 0.2).union(_rect(2.9, 0, 5, 0.2)))
    for name, rect in (("north", _rect(0, 3.8, 5, 4)), ("west", _rect(0, 0.2, 0.2, 3.8)),
                       ("east", _rect(4.8, 0.2, 5, 3.8))):
        geoms, cls, _ = _by_name(p, name)
        assert len(geoms) == 1 and geoms[0].geom_type == "Polygon" and _same(geoms[0], rect)
        assert set(cls) == {"wall"}
    (door,), cls, gid = _by_name(p, "door")
    assert cls[0] == "door" and gid == els["door"].GlobalId
    assert _same(door, _rect(2.0, 0.075, 2.9, 0.125))
    (column,), cls, _ = _by_name(p, "column")
    assert cls[0] == "column" and _same(column, _rect(2.35, 1.85, 2.65, 2.15))
    # layers are the IFC types; element_info names every element with its type and storey
    assert set(p.layers) == {"IfcWall", "IfcDoor", "IfcColumn"}
    assert p.element_info[els["south"].GlobalId] == {"name": "south", "type": "IfcWall",
                                                     "storey": "EG"}
    assert set(p.element_ids) <= set(p.element_info)
    # the floor is the slab's footprint, the room the space's section
    assert _same(p.world_geometry(p.floor), _rect(0, 0, 5, 4))
    assert len(p.rooms) == 1 and _same(p.world_geometry(p.rooms[0]), _rect(0.2, 0.2, 4.8, 3.8))
    # the opening is a void: no element, not even an unmapped one
    assert els["door opening"].GlobalId not in p.element_info
    assert p.unmapped_layers == {}
    assert p.mapped_layers["IfcWall"] == "wall" and p.mapped_layers["IfcSlab"] == "floor"
    assert p.counts() == {"wall": 5, "column": 1, "door": 1}


def test_millimetre_model_reads_in_metres(tmp_path):
    m = Model("mm")
    st = m.storey("EG", 0.0)
    box_room(m, st)
    p = read_ifc(m.write(tmp_path / "mm.ifc"), PlanConfig())[0]
    (column,), _, _ = _by_name(p, "column")
    assert _same(column, _rect(2.35, 1.85, 2.65, 2.15))
    assert _same(p.world_geometry(p.floor), _rect(0, 0, 5, 4))
    assert "elevation 0.00 m, cut at z = 1.20 m" in " ".join(p.notes)


def test_ifc2x3_model(tmp_path):
    m = Model(schema="IFC2X3")
    st = m.storey("EG", 0.0)
    els = box_room(m, st)
    m.pset(els["south"], "Pset_WallCommon", LoadBearing=True)
    p = read_ifc(m.write(tmp_path / "old.ifc"), PlanConfig(
        where=("Pset_WallCommon.LoadBearing=True",)))[0]
    assert p.counts() == {"wall": 5, "column": 1, "door": 1}
    (column,), _, _ = _by_name(p, "column")
    assert _same(column, _rect(2.35, 1.85, 2.65, 2.15))
    assert _controlled_names(p) == {"south"}
    assert _same(p.world_geometry(p.floor), _rect(0, 0, 5, 4))


def test_wall_with_window(tmp_path):
    """A 4 m wall with a 1.0 m window (sill 0.9 m, head 2.1 m) at x = 1.5 .. 2.5."""
    m = Model()
    st = m.storey("EG", 0.0)
    wall = m.wall(st, 4.0, name="wall")
    op = m.opening(wall, None, 1.0, 1.2, 1.5, 0.0, 0.9)
    window = m.box("IfcWindow", st, 1.0, 0.06, 1.2, 1.5, 0.07, 0.9, name="window")
    m.fill(op, window)
    path = m.write(tmp_path / "window.ifc")
    p = read_ifc(path, PlanConfig())[0]
    pieces, _, _ = _by_name(p, "wall")
    assert _same(shapely.union_all(pieces), _rect(0, 0, 1.5, 0.2).union(_rect(2.5, 0, 4, 0.2)))
    (pane,), cls, _ = _by_name(p, "window")
    assert cls[0] == "window" and _same(pane, _rect(1.5, 0.07, 2.5, 0.13))
    # below the sill the wall is whole and the window is absent
    low = read_ifc(path, PlanConfig(cut_height=0.5))[0]
    (whole,), _, _ = _by_name(low, "wall")
    assert _same(whole, _rect(0, 0, 4, 0.2))
    assert "window" not in {i["name"] for i in low.element_info.values()}
    assert not (low.classes == "window").any()


def test_a_door_that_only_fills_an_opening(tmp_path):
    """Some exporters contain the wall in the storey but the door only in the wall's
    opening: the door is still the storey's."""
    m = Model()
    st = m.storey("EG", 0.0)
    wall = m.wall(st, 4.0, name="wall")
    op = m.opening(wall, None, 0.9, 2.1, 1.0, 0.0)
    door = m.box("IfcDoor", None, 0.9, 0.05, 2.1, 1.0, 0.075, name="door")
    m.fill(op, door)
    p = read_ifc(m.write(tmp_path / "fill.ifc"), PlanConfig())[0]
    (leaf,), cls, _ = _by_name(p, "door")
    assert cls[0] == "door" and _same(leaf, _rect(1.0, 0.075, 1.9, 0.125))
    assert not any("no IfcBuildingStorey" in n for n in p.notes)


def test_elements_the_plane_misses_are_absent(tmp_path):
    m = Model()
    st = m.storey("EG", 0.0)
    m.wall(st, 4.0, name="wall")
    m.box("IfcFurniture", st, 1.0, 0.6, 0.75, 1.0, 1.0, name="table")  # below the cut
    m.box("IfcFurniture", st, 1.0, 0.5, 2.0, 1.0, 2.0, name="cupboard")  # across it
    m.column(st, 3.0, 3.0, z=1.5, height=1.0, name="stub")  # above it
    p = read_ifc(m.write(tmp_path / "miss.ifc"), PlanConfig())[0]
    names = {i["name"] for i in p.element_info.values()}
    assert names == {"wall", "cupboard"}
    (cupboard,), cls, _ = _by_name(p, "cupboard")
    assert cls[0] == "obstacle" and _same(cupboard, _rect(1.0, 2.0, 2.0, 2.5))


def test_slabs(tmp_path):
    """Slabs below the cut are the floor (their footprint, less their openings); a slab
    across the cut (a sloped roof, here a block from 0.5 to 2 m) is an obstacle."""
    m = Model()
    st = m.storey("EG", 0.0)
    m.wall(st, 6.0, name="wall")
    floor = m.slab(st, [(0, 0), (6, 0), (6, 5), (0, 5)], top=0.0, name="floor")
    m.opening(floor, None, 1.0, 1.0, 4.0, 3.0, -0.5)  # a 1 x 0.6 m shaft at (4..5, 2.8..3.4)
    m.slab(st, [(1, 1), (2, 1), (2, 2), (1, 2)], depth=1.5, top=2.0, name="block")
    m.slab(st, [(0, 0), (6, 0), (6, 5), (0, 5)], top=2.9, name="ceiling")  # above: no part
    p = read_ifc(m.write(tmp_path / "slabs.ifc"), PlanConfig())[0]
    shaft = _rect(4.0, 2.8, 5.0, 3.4)
    assert _same(p.world_geometry(p.floor), _rect(0, 0, 6, 5).difference(shaft))
    (block,), cls, _ = _by_name(p, "block")
    assert cls[0] == "obstacle" and _same(block, _rect(1, 1, 2, 2))
    assert "1 IfcSlab cross the cut (sloped roofs): their sections are obstacles" in p.notes
    assert "ceiling" not in {i["name"] for i in p.element_info.values()}


def test_parts_of_aggregates(tmp_path):
    """A curtain wall made of plates, and a stair made of a flight and a stringer: the
    parts are their aggregate (its class, its GlobalId); a stair is its footprint."""
    m = Model()
    st = m.storey("EG", 0.0)
    m.wall(st, 4.0, name="wall")
    cw = ifcopenshell.api.root.create_entity(m.file, "IfcCurtainWall", name="facade")
    ifcopenshell.api.spatial.assign_container(m.file, products=[cw], relating_structure=st)
    m.box("IfcPlate", cw, 2.0, 0.02, 2.7, 0.0, 2.0, name="pane 1")
    m.box("IfcPlate", cw, 2.0, 0.02, 2.7, 2.0, 2.0, name="pane 2")
    stair = ifcopenshell.api.root.create_entity(m.file, "IfcStair", name="stair")
    ifcopenshell.api.spatial.assign_container(m.file, products=[stair], relating_structure=st)
    m.box("IfcStairFlight", stair, 3.0, 1.0, 2.7, 0.5, 4.0, name="flight")
    m.box("IfcMember", stair, 3.0, 0.05, 3.6, 0.5, 5.0, name="stringer")
    p = read_ifc(m.write(tmp_path / "parts.ifc"), PlanConfig())[0]
    facade, cls, gid = _by_name(p, "facade")
    assert gid == cw.GlobalId and set(cls) == {"wall"}
    assert set(p.layers[p.element_ids == gid]) == {"IfcCurtainWall"}
    assert _same(shapely.union_all(facade), _rect(0, 2.0, 4.0, 2.02))
    # the flight and the stringer are parts of the stair: its class, its GlobalId
    parts, cls, gid = _by_name(p, "stair")
    assert gid == stair.GlobalId and set(cls) == {"stair"}
    assert _same(shapely.union_all(parts), _rect(0.5, 4.0, 3.5, 5.05))
    assert not {"flight", "stringer"} & {i["name"] for i in p.element_info.values()}
    assert p.unmapped_layers == {}


def test_unmapped_elements_are_counted(tmp_path):
    m = Model()
    st = m.storey("EG", 0.0)
    m.wall(st, 4.0, name="wall")
    m.box("IfcCovering", st, 1.0, 0.02, 2.0, 0.0, 0.2)
    m.box("IfcBuildingElementProxy", st, 1.0, 1.0, 2.0, 1.0, 1.0)
    m.box("IfcBuildingElementProxy", st, 1.0, 1.0, 2.0, 3.0, 1.0)
    m.wall(m.building, 3.0, 0.0, 5.0, name="loose")  # in the building, not in a storey
    p = read_ifc(m.write(tmp_path / "proxy.ifc"), PlanConfig())[0]
    assert p.unmapped_layers == {"IfcCovering": 1, "IfcBuildingElementProxy": 2}
    assert set(p.classes) == {"wall"}
    assert any(n.startswith("elements in no IfcBuildingStorey") and n.endswith(": 1 IfcWall")
               for n in p.notes)
    assert "loose" not in {i["name"] for i in p.element_info.values()}


def test_beams_above_the_cut(tmp_path):
    """A beam at z = 2.3 .. 2.5 below the ceiling: projected with --beams, else absent; a
    beam across the cut is cut like any element."""
    m = Model()
    st = m.storey("EG", 0.0)
    m.storey("OG", 3.0)
    box_room(m, st)
    m.box("IfcBeam", st, 4.6, 0.2, 0.2, 0.2, 1.9, 2.3, name="beam")
    m.box("IfcBeam", st, 1.0, 0.1, 0.2, 1.0, 3.0, 1.1, name="low beam")
    without = read_ifc(m.write(tmp_path / "beam.ifc"), PlanConfig(storey="EG"))[0]
    assert {i["name"] for i in without.element_info.values()} >= {"low beam"}
    assert "beam" not in {i["name"] for i in without.element_info.values()}
    (low,), _, _ = _by_name(without, "low beam")
    assert _same(low, _rect(1.0, 3.0, 2.0, 3.1))
    with_beams = read_ifc(str(tmp_path / "beam.ifc"), PlanConfig(storey="EG", beams=True))[0]
    (beam,), cls, _ = _by_name(with_beams, "beam")
    assert cls[0] == "beam" and _same(beam, _rect(0.2, 1.9, 4.8, 2.1))


# --- storeys and elevations -----------------------------------------------------------------


@pytest.fixture
def two_storeys(tmp_path):
    """'EG' at 0 m holds the box room; 'OG' at 3 m one 6 m wall along y = 10."""
    m = Model()
    og = m.storey("OG", 3.0)  # written first: the reader sorts by elevation
    eg = m.storey("EG", 0.0)
    box_room(m, eg)
    m.wall(og, 6.0, 0.0, 10.0, 3.0, name="upper")
    m.slab(og, [(0, 9), (6, 9), (6, 11), (0, 11)], top=3.0, name="upper floor")
    return m.write(tmp_path / "two.ifc")


def test_two_storeys(two_storeys):
    eg, og = read_ifc(two_storeys, PlanConfig())
    assert (eg.storey, og.storey) == ("EG", "OG")
    assert {i["name"] for i in og.element_info.values()} == {"upper", "upper floor"}
    assert {i["storey"] for i in og.element_info.values()} == {"OG"}
    (upper,), _, _ = _by_name(og, "upper")
    assert _same(upper, _rect(0, 10, 6, 10.2))
    assert _same(og.world_geometry(og.floor), _rect(0, 9, 6, 11))
    assert "elevation 3.00 m, cut at z = 4.20 m" in " ".join(og.notes)
    assert "upper" not in {i["name"] for i in eg.element_info.values()}


def test_storey_filter(two_storeys):
    (og,) = read_ifc(two_storeys, PlanConfig(storey="OG"))
    assert og.storey == "OG"
    with pytest.raises(ScanPlanError, match=r"no storey named 'Keller'.*'EG', 'OG'"):
        read_ifc(two_storeys, PlanConfig(storey="Keller"))


def test_elevation_falls_back_to_the_geometry(tmp_path):
    """Both storeys say 0 m (attribute and placement), but the upper one's walls stand at
    z = 3 m: its elevation comes from its walls, with a note."""
    m = Model()
    eg = m.storey("EG", 0.0)
    og = m.storey("OG", 0.0)
    box_room(m, eg)
    m.wall(og, 6.0, 0.0, 10.0, 3.0, name="upper")
    eg_plan, og_plan = read_ifc(m.write(tmp_path / "flat.ifc"), PlanConfig())
    (upper,), _, _ = _by_name(og_plan, "upper")
    assert _same(upper, _rect(0, 10, 6, 10.2))
    notes = " ".join(og_plan.notes)
    assert "elevation 3.00 m taken from the geometry" in notes
    assert "cut at z = 4.20 m" in notes
    assert not any("geometry" in n for n in eg_plan.notes)


def test_elevation_from_the_placement_when_unset(tmp_path):
    m = Model()
    eg = m.storey("EG", None, z=0.0)
    og = m.storey("OG", None, z=3.0)
    box_room(m, eg)
    m.wall(og, 6.0, 0.0, 10.0, 3.0, name="upper")
    _, og_plan = read_ifc(m.write(tmp_path / "unset.ifc"), PlanConfig())
    assert any("Elevation is not set" in n and "3.00 m taken from the storey's placement" in n
               for n in og_plan.notes)


# --- what is controlled -------------------------------------------------------------------


@pytest.fixture
def load_bearing(tmp_path):
    m = Model()
    st = m.storey("EG", 0.0)
    els = box_room(m, st)
    for name in ("south", "north"):
        m.pset(els[name], "Pset_WallCommon", LoadBearing=True, ThermalTransmittance=0.5)
    for name in ("west", "east"):
        m.pset(els[name], "Pset_WallCommon", LoadBearing=False)
    return m.write(tmp_path / "psets.ifc"), els


def _controlled_names(plan):
    assert plan.controlled is not None and len(plan.controlled) == len(plan.geometry)
    return {plan.element_info[g]["name"] for g in plan.element_ids[plan.controlled]}


def test_bad_filters(load_bearing):
    path, _ = load_bearing
    with pytest.raises(ScanPlanError, match="--where 'LoadBearing=True'.*PSET.PROPERTY=VALUE"):
        read_ifc(path, PlanConfig(where=("LoadBearing=True",)))
    with pytest.raises(ScanPlanError, match="IfcWal.*not an IFC entity"):
        read_ifc(path, PlanConfig(target_types=("IfcWal",)))


def test_controlled_by_type(load_bearing):
    path, _ = load_bearing
    p = read_ifc(path, PlanConfig(target_types=("IfcColumn",)))[0]
    assert _controlled_names(p) == {"column"}
    # a supertype names its subtypes: walls, the column and the door are building elements
    p = read_ifc(path, PlanConfig(target_types=("IfcBuildingElement",)))[0]
    assert p.controlled.all()


def test_controlled_by_property(load_bearing):
    path, _ = load_bearing
    p = read_ifc(path, PlanConfig(where=("Pset_WallCommon.LoadBearing=True",)))[0]
    assert _controlled_names(p) == {"south", "north"}
    # the south wall has two pieces: both are controlled
    assert int(p.controlled.sum()) == 3
    p = read_ifc(path, PlanConfig(where=("pset_wallcommon.loadbearing=false",)))[0]
    assert _controlled_names(p) == {"west", "east"}
    p = read_ifc(path, PlanConfig(where=("Pset_WallCommon.ThermalTransmittance=0.50",
                                         "Pset_WallCommon.LoadBearing=TRUE"),
                                  target_types=("IfcWall",)))[0]
    assert _controlled_names(p) == {"south", "north"}
    p = read_ifc(path, PlanConfig(where=("Pset_WallCommon.LoadBearing=True",),
                                  target_types=("IfcColumn",)))[0]
    assert _controlled_names(p) == set()


# --- georeferencing -----------------------------------------------------------------------


@pytest.mark.parametrize("unit,scale", [("m", None), ("m", 1.0), ("mm", 0.001), ("mm", None)])
def test_map_conversion(tmp_path, unit, scale):
    """map = (E, N) + R(30 deg) * local: the column's centre (2.5, 2.0) lands at
    E + 2.5 cos 30 - 2 sin 30, N + 2.5 sin 30 + 2 cos 30."""
    m = Model(unit)
    st = m.storey("EG", 0.0)
    box_room(m, st)
    m.map_conversion(500_000.0, 5_400_000.0, 30.0, scale=scale)
    p = read_ifc(m.write(tmp_path / "geo.ifc"), PlanConfig())[0]
    assert p.crs == "EPSG:25832"
    col = p.geometry[p.classes == "column"][0].centroid
    t = math.radians(30.0)
    expect = (500_000.0 + 2.5 * math.cos(t) - 2.0 * math.sin(t),
              5_400_000.0 + 2.5 * math.sin(t) + 2.0 * math.cos(t))
    assert np.allclose(p.world_xy([col.x, col.y])[0], expect, atol=1e-6)
    assert any("IfcMapConversion" in n for n in p.notes)
    # --crs renames the CRS
    q = read_ifc(str(tmp_path / "geo.ifc"), PlanConfig(crs="EPSG:4647"))[0]
    assert q.crs == "EPSG:4647"


def test_site_reference_and_true_north(tmp_path):
    """No map conversion: the site's latitude and longitude go to their UTM zone, and the
    model is turned so that its true north is north: points 10 m towards true north and
    true east of the site's origin land where pyproj's geodesic puts them."""
    from pyproj import Geod, Transformer

    lat, lon, north = 49.100435, 8.436539, -50.0
    m = Model()
    st = m.storey("EG", 0.0)
    box_room(m, st)
    m.site_reference(lat, lon, north)
    p = read_ifc(m.write(tmp_path / "site.ifc"), PlanConfig())[0]
    assert p.crs == "EPSG:32632"
    assert any("RefLatitude" in n for n in p.notes)
    tr = Transformer.from_crs("EPSG:4326", "EPSG:32632", always_xy=True)
    geod = Geod(ellps="WGS84")
    t = math.radians(north)  # true north, anticlockwise from the model's +y
    for azimuth, direction in ((0.0, (-math.sin(t), math.cos(t))),
                               (90.0, (math.cos(t), math.sin(t))),
                               (None, (0.0, 0.0))):
        lon2, lat2 = (lon, lat) if azimuth is None else geod.fwd(lon, lat, azimuth, 10.0)[:2]
        expect = tr.transform(lon2, lat2)
        world = p.world_xy(_local(p, 10.0 * np.array(direction)))[0]
        assert np.allclose(world, expect, atol=0.01), (azimuth, world, expect)


def _local(p, xy):
    """IFC world metres -> the plan's local metres (build() shifts the plan to a round
    origin near it): the column's centre is (2.5, 2.0) in the model."""
    col = p.geometry[p.classes == "column"][0].centroid
    return np.asarray(xy, dtype=float) - (np.array([2.5, 2.0]) - [col.x, col.y])


def test_no_georeferencing(box):
    path, _ = box
    p = read_ifc(path, PlanConfig())[0]
    assert p.crs is None and "no georeferencing: local coordinates" in p.notes
    q = read_ifc(path, PlanConfig(crs="EPSG:25832", origin=(1000.0, 2000.0)))[0]
    assert q.crs == "EPSG:25832"
    col = q.geometry[q.classes == "column"][0].centroid
    assert np.allclose(q.world_xy([col.x, col.y])[0], (1002.5, 2002.0))


# --- bad input ------------------------------------------------------------------------------


def test_missing_and_corrupt_files(tmp_path):
    with pytest.raises(ScanPlanError, match="no such file"):
        read_ifc(str(tmp_path / "nothing.ifc"), PlanConfig())
    bad = tmp_path / "bad.ifc"
    bad.write_text("this is not a BIM model\n")
    with pytest.raises(ScanPlanError, match=r"bad\.ifc: not an IFC file"):
        read_ifc(str(bad), PlanConfig())
    empty = tmp_path / "empty.ifc"
    empty.write_bytes(b"")
    with pytest.raises(ScanPlanError, match="not an IFC file"):
        read_ifc(str(empty), PlanConfig())


def test_no_storeys(tmp_path):
    m = Model()
    m.wall(m.building, 4.0, name="wall")
    with pytest.raises(ScanPlanError, match="no IfcBuildingStorey"):
        read_ifc(m.write(tmp_path / "flat.ifc"), PlanConfig())


def test_no_walls_at_the_cut(tmp_path):
    """'EG' has its room; 'Dach' (at 3 m) only a 0.8 m parapet, which a 1.2 m cut misses."""
    m = Model()
    eg = m.storey("EG", 0.0)
    dach = m.storey("Dach", 3.0)
    box_room(m, eg)
    m.wall(dach, 4.0, 0.0, 0.0, 3.0, height=0.8, name="parapet")
    path = m.write(tmp_path / "parapet.ifc")
    with pytest.raises(ScanPlanError, match=r"storey 'Dach' has no wall at the cut height "
                                            r"1\.2 m.*--cut-height"):
        read_ifc(path, PlanConfig(storey="Dach"))
    (eg_plan,) = read_ifc(path, PlanConfig())  # every storey: Dach is skipped, and said so
    assert eg_plan.storey == "EG"
    assert any(n.startswith("skipped: storey 'Dach'") for n in eg_plan.notes)
    (dach_plan,) = read_ifc(path, PlanConfig(storey="Dach", cut_height=0.5))
    assert {i["name"] for i in dach_plan.element_info.values()} == {"parapet"}
    with pytest.raises(ScanPlanError, match=r"no storey has a wall at the cut height 3\.0 m"):
        read_ifc(path, PlanConfig(cut_height=3.0))


# --- into the planner -------------------------------------------------------------------------


def test_read_plan_and_plan_the_box_room(box):
    from scanplan_qgis.pipeline import plan

    path, _ = box
    fp = read_plan(path, PlanConfig())
    assert fp.storey == "EG"
    result = plan(fp, PlanConfig(selector="greedy"))
    assert len(result.selection.stations) >= 1 and result.selection.coverage >= 0.9


# --- the real models in ../shared/data ----------------------------------------------------------


@pytest.fixture(scope="module")
def shared():
    if not SHARED.is_dir():
        pytest.skip(f"{SHARED} is absent: the real IFC models are not here")
    return SHARED


def test_fzk_haus(shared):
    eg, dg = read_ifc(str(shared / "AC20-FZK-Haus.ifc"), PlanConfig())
    assert (eg.storey, dg.storey) == ("Erdgeschoss", "Dachgeschoss")
    assert {"wall", "door", "window", "stair"} <= set(eg.classes)
    assert {"wall", "window"} <= set(dg.classes)
    # 12 x 10 m ground slab; the attic floor has the stair's hole
    assert eg.floor.area == pytest.approx(120.0, abs=0.5)
    assert len(shapely.get_parts(dg.floor)) == 1 and len(dg.floor.interiors) == 1
    assert len(eg.rooms) == 6 and len(dg.rooms) == 1
    assert (eg.classes == "door").any() and len({eg.element_info[g]["name"] for g in
                                                 eg.element_ids[eg.classes == "door"]}) == 5
    assert dg.unmapped_layers == {"IfcMember": 42}  # the roof's rafters
    assert eg.crs == "EPSG:32632"  # from the site's reference latitude and longitude
    x, y = eg.world_xy(np.array(eg.floor.centroid.coords))[0]
    assert 458_000 < x < 460_000 and 5_438_000 < y < 5_440_000
    assert "elevation 2.70 m, cut at z = 3.90 m" in " ".join(dg.notes)
    for plan in (eg, dg):
        assert all(info["storey"] == plan.storey for info in plan.element_info.values())


def test_ifc_plan_keeps_the_spaces_global_ids(shared, tmp_path):
    from helpers import run_cli

    ifc = shared / "AC20-FZK-Haus.ifc"
    gpkg = tmp_path / "floors.gpkg"
    assert run_cli("ifc-plan", ifc, "-o", gpkg, "-q").returncode == 0
    rooms = gpd.read_file(gpkg, layer="rooms")
    eg = read_ifc(str(ifc), PlanConfig())[0]
    assert len(eg.room_ids) == len(eg.rooms) == 6
    assert set(eg.room_ids) <= set(rooms.global_id)
    assert rooms.global_id.str.len().eq(22).all()  # IfcSpace GlobalIds, not room1, room2
    assert set(rooms.ifc_type) == {"IfcSpace"}


def test_example_hom_elevations_from_placements(shared):
    plans = read_ifc(str(shared / "ExampleHOM.ifc"), PlanConfig())
    assert [p.storey for p in plans] == ["GroundFloor", "1stFloor", "attic"]
    for p, z in zip(plans, (0.0, 2.88, 5.68), strict=True):
        assert any("Elevation is not set" in n for n in p.notes)
        assert f"elevation {z:.2f} m" in " ".join(p.notes)
        assert (p.classes == "wall").any()


@pytest.mark.parametrize("file,storey", [
    ("AC20-FZK-Haus.ifc", "Erdgeschoss"), ("AC20-FZK-Haus.ifc", "Dachgeschoss"),
    ("ExampleHOM.ifc", "GroundFloor"), ("ExampleHOM.ifc", "1stFloor"),
    ("ExampleHOM.ifc", "attic")])
def test_real_models_plan_every_storey(shared, file, storey):
    """Default options (robot radius 0.3 m, safety 0.2 m, 0.5 m grid, 5 m range)."""
    from scanplan_qgis.pipeline import plan

    config = PlanConfig(selector="greedy", storey=storey)
    (fp,) = read_ifc(str(shared / file), config)
    result = plan(fp, config)
    assert len(result.selection.stations) >= 1
    assert result.selection.coverage >= 0.9
    assert result.route_length > 0 or len(result.selection.stations) == 1
