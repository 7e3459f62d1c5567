"""Processing parameters generated from the engine's PlanConfig, and back to CLI options.

Defaults and help texts live in one place, the engine's pure-stdlib ``config`` module; this
module gives each field a QGIS-style name, a label with its unit and an advanced flag, and
turns the values a user chose back into the engine's command-line options. The widget
follows the field's type, so a field the engine gains later still gets a working
parameter (advanced, named after the field) until it is given a label here.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterable
from dataclasses import dataclass

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingAlgorithm,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsProcessingParameterString,
)

from ..scanplan_qgis.classes import CLASSES, parse_layer_rule
from ..scanplan_qgis.config import PlanConfig

DEFAULTS = PlanConfig()
FIELDS = {f.name: f for f in dataclasses.fields(PlanConfig)}


@dataclass(frozen=True)
class Spec:
    """How one PlanConfig field appears in QGIS."""

    field: str
    name: str
    label: str
    advanced: bool = False
    minimum: float | None = None
    maximum: float | None = None


# Order is dialog order. Labels carry the unit; the engine works in metres throughout.
SPECS: tuple[Spec, ...] = (
    Spec("grid", "GRID_SPACING", "Candidate grid spacing (m)", minimum=0.01),
    Spec("max_range", "MAX_RANGE", "Maximum scanner range (m)", minimum=0.1),
    Spec("coverage", "COVERAGE", "Coverage target (fraction, 0.9 = 90 %)", minimum=0.01,
         maximum=1.0),
    Spec("coverage_by_class", "COVERAGE_BY_CLASS",
         "Coverage target per class (CLASS=FRACTION; …)", advanced=True),
    Spec("targets", "TARGET_CLASSES", "Elements to scan"),
    # scan quality: what counts as seen, and what the plan must register
    Spec("max_incidence", "MAX_INCIDENCE", "Largest incidence angle (degrees)", minimum=0.1,
         maximum=90.0),
    Spec("min_range", "MIN_RANGE", "Minimum scanner range (m)", advanced=True, minimum=0.0),
    Spec("angular_step", "ANGULAR_STEP", "Scanner angular step (degrees)", advanced=True,
         minimum=1e-6),
    Spec("max_spacing", "MAX_SPACING", "Largest point spacing (m)", advanced=True,
         minimum=1e-6),
    Spec("column_views", "COLUMN_VIEWS", "Columns seen from two sides (90° apart)",
         advanced=True),
    Spec("min_overlap", "MIN_OVERLAP", "Registration overlap between scans (m of surface)",
         advanced=True, minimum=1e-6),
    Spec("robot_radius", "ROBOT_RADIUS", "Platform radius (m)", minimum=0.0),
    Spec("safety", "SAFETY_DISTANCE", "Safety distance of stations (m)", minimum=0.0),
    Spec("doors_as_stations", "DOORS_AS_STATIONS", "Add a station in every door"),
    Spec("start", "START_POINT", "Start of the route"),
    Spec("max_stations", "MAX_STATIONS", "Maximum number of stations", advanced=True, minimum=1),
    Spec("coverage_of", "COVERAGE_OF", "Coverage is a fraction of", advanced=True),
    Spec("selector", "SELECTOR", "Station selection method", advanced=True),
    Spec("selector_time_limit", "TIME_LIMIT", "Time limit of the exact selection (s)",
         advanced=True, minimum=0.1),
    Spec("resolution", "RESOLUTION", "Occupancy cell size (m)", advanced=True, minimum=0.001),
    Spec("step", "STEP", "Discretisation step (m)", advanced=True, minimum=0.0005),
    Spec("curve_tolerance", "CURVE_TOLERANCE", "Curve flattening tolerance (m)", advanced=True,
         minimum=0.0001),
    Spec("ray_spacing", "RAY_SPACING", "Ray spacing at maximum range (cells)", advanced=True,
         minimum=0.01),
    Spec("sight_obstacles", "SIGHT_OBSTACLES", "Elements that block the line of sight",
         advanced=True),
    Spec("doors_block_sight", "DOORS_BLOCK_SIGHT", "Doors are closed (block the line of sight)",
         advanced=True),
    Spec("solid_classes", "SOLID_CLASSES", "Elements whose outlines are solid", advanced=True),
    Spec("nav_obstacles", "NAV_OBSTACLES", "Elements the platform cannot drive through",
         advanced=True),
    Spec("nav_resolution", "NAV_RESOLUTION", "Navigation grid cell size (m)", advanced=True,
         minimum=0.005),
    Spec("reachable_only", "REACHABLE_ONLY", "Only places the platform can reach",
         advanced=True),
    Spec("bridge", "BRIDGE", "Bridge parts the platform cannot reach (carried legs)",
         advanced=True),
    Spec("seed", "SEED", "Random seed of the ant colony", advanced=True, minimum=0),
    Spec("aco_ants", "ACO_ANTS", "Ants per iteration", advanced=True, minimum=1),
    Spec("aco_iterations", "ACO_ITERATIONS", "Ant colony iterations", advanced=True, minimum=1),
    # the input: placing a drawing on the map, reading drawings and grids
    Spec("layers", "LAYER_MAPPING", "Layer mapping (CLASS=PATTERN; …)"),
    Spec("units", "UNITS", "Drawing unit (DXF; empty = from the drawing)", advanced=True),
    Spec("crs", "CRS", "CRS of the drawing (DXF, or layers without one)", advanced=True),
    Spec("origin", "ORIGIN", "Map position of the drawing's origin (DXF)", advanced=True),
    Spec("rotation", "ROTATION", "Rotation of the drawing (degrees, counter-clockwise)",
         advanced=True),
    Spec("scale", "SCALE", "Scale of the drawing", advanced=True, minimum=1e-9),
    Spec("door_width", "DOOR_WIDTH", "Widest door when the floor is inferred (m)",
         advanced=True, minimum=0.0),
    Spec("inside", "INSIDE_POINT", "A point inside the building (inferred floor)",
         advanced=True),
    Spec("occupied_threshold", "OCCUPIED_THRESHOLD", "Occupied value of a raster plan",
         advanced=True),
    Spec("despeckle", "DESPECKLE", "Remove specks of up to N cells (raster plan)",
         advanced=True, minimum=0),
    Spec("close_gaps", "CLOSE_GAPS", "Close wall gaps up to (m, raster plan)", advanced=True,
         minimum=0.0),
    Spec("storey", "STOREY", "IFC storey to plan (empty: every storey)", advanced=True),
    Spec("cut_height", "CUT_HEIGHT", "IFC section height above the storey (m)", advanced=True,
         minimum=0.0),
    Spec("target_types", "TARGET_TYPES", "IFC entity types to control (IfcWall,IfcColumn,…)",
         advanced=True),
    Spec("where", "WHERE", "IFC property filter (PSET.PROPERTY=VALUE; …)", advanced=True),
    Spec("beams", "IFC_BEAMS", "Add the IFC beams above the cut", advanced=True),
    Spec("element_threshold", "ELEMENT_THRESHOLD", "Element counts as missed below (fraction "
         "seen)", advanced=True, minimum=0.0, maximum=1.0),
)

#: Names the plan inputs use (inputs.py): an engine field must not take one of them
RESERVED = {"INPUT", "CLASS_FIELD", "GRID", "PLAN_FILE", "OUTPUT", "WALLS", "COLUMNS", "DOORS",
            "STAIRS", "FLOOR", "ROOMS", "WINDOWS", "BEAMS", "OBSTACLES"}


def _fallback(name: str) -> Spec:
    """A field the engine gained after this table was written: shown, advanced, named
    after the field, so that 'every engine parameter' stays true until it gets a label."""
    first = FIELDS[name].metadata["help"].split(".")[0]
    upper = name.upper()
    return Spec(name, f"ENGINE_{upper}" if upper in RESERVED else upper, first[:70],
                advanced=True)


#: class_field is the CLASS_FIELD field parameter of the plan input (inputs.py)
_LISTED = {s.field for s in SPECS} | {"class_field"}
SPECS += tuple(_fallback(n) for n in FIELDS if n not in _LISTED)
SPECS = tuple(s for s in SPECS if s.field in FIELDS)  # a field the engine dropped
BY_FIELD = {s.field: s for s in SPECS}
#: an option two fields share (--coverage: one fraction, or CLASS=FRACTION per class) is
#: named after the first of them
BY_CLI: dict[str, Spec] = {}
for _spec in SPECS:
    BY_CLI.setdefault(FIELDS[_spec.field].metadata["cli"], _spec)

#: Fields about reading the input, shown by every algorithm (advanced but the mapping)
_INPUT_GROUP = ("layers", "units", "crs", "origin", "rotation", "scale", "door_width",
                "inside", "occupied_threshold", "despeckle", "close_gaps", "storey",
                "cut_height", "target_types", "where", "beams")
INPUT_FIELDS = tuple(n for n in _INPUT_GROUP if n in FIELDS)
DISCRETISE = ("resolution", "step", "curve_tolerance")
CANDIDATE_FIELDS = ("grid", "robot_radius", "safety", "solid_classes")
VISIBILITY = ("max_range", "min_range", "max_incidence", "angular_step", "max_spacing",
              "ray_spacing", "sight_obstacles", "doors_block_sight")
SELECTION = ("coverage", "coverage_by_class", "targets", "coverage_of", "max_stations",
             "selector", "selector_time_limit", "column_views", "min_overlap",
             "doors_as_stations", "element_threshold")
ROUTE_FIELDS = ("start", "robot_radius", "nav_obstacles", "nav_resolution", "reachable_only",
                "bridge", "seed", "aco_ants", "aco_iterations")
#: Every engine parameter but the input group: what scanplan:route shows
ALL_FIELDS = tuple(s.field for s in SPECS if s.field not in INPUT_FIELDS)


def kind(field: str) -> str:
    """The widget a field needs, from its type annotation (PlanConfig's are strings)."""
    t = str(FIELDS[field].type).replace(" ", "")
    if field == "crs":
        return "crs"
    if t.startswith("tuple[tuple[str,str]"):
        return "rules"
    if t.startswith("tuple[tuple[str,float]"):
        return "fractions"
    if t.startswith("tuple[str,"):
        default = getattr(DEFAULTS, field)
        # element classes (targets, obstacles) get a checklist; other lists are text
        return "classes" if default and set(default) <= set(CLASSES) else "strings"
    if t.startswith("tuple[float,float]"):
        return "point"
    if t.startswith("bool"):
        return "bool"
    if t.startswith("int"):
        return "int"
    if t.startswith("float"):
        return "float"
    if "choices" in FIELDS[field].metadata:
        return "choice"
    return "text"


def optional(field: str) -> bool:
    return "None" in str(FIELDS[field].type) or getattr(DEFAULTS, field) is None


def label_of_cli(match: re.Match) -> str:
    spec = BY_CLI.get(match.group(0))
    return f"'{spec.label}'" if spec else match.group(0)


def in_dialog_terms(message: str) -> str:
    """An engine message with its --options named as in the dialog (and for qgis_process)."""
    def name(match: re.Match) -> str:
        spec = BY_CLI.get(match.group(0))
        return f"'{spec.label}' ({spec.name})" if spec else match.group(0)

    return re.sub(r"(?<![\w-])--[a-z][a-z-]*", name, message)


def field_help(name: str) -> str:
    """The engine's help text, with its --options renamed to the dialog's labels."""
    text = re.sub(r"--[a-z][a-z-]*", label_of_cli, FIELDS[name].metadata["help"])
    default = getattr(DEFAULTS, name)
    if kind(name) == "strings":
        text += " Separate several values with ';'."
    elif kind(name) == "fractions":
        text = re.sub(r" On the command line: .*$", "", text)
        text += (" Separate several with ';', for example wall=0.9;column=0.95. Empty: every "
                 "class uses the coverage target.")
    if name == "layers":
        text += (" Separate rules with ';' or new lines, for example wall=A-WALL*;door=A-DOOR*. "
                 "A rule ignore=PATTERN drops matching layers. Default names (walls, doors, "
                 "A-WALL, …) are recognised without rules.")
    elif name == "origin":
        text = ("Map position of the drawing's point (0, 0), in the CRS of the drawing: it "
                "places a drawing in local coordinates on the map.")
    elif name == "start":
        text = ("Where the platform starts; the route then begins at the station nearest to "
                "it. Empty: the shortest open route, starting anywhere.")
    elif kind(name) == "classes":
        text += f" Default: {', '.join(default)}."
    elif default not in (None, (), False, "") and not isinstance(default, bool) \
            and "Default:" not in text:
        text += f" Default: {default}."
    return text


def make_parameter(field: str) -> QgsProcessingParameterDefinition:
    spec = BY_FIELD[field]
    default = getattr(DEFAULTS, field)
    meta = FIELDS[field].metadata
    k = kind(field)
    p: QgsProcessingParameterDefinition
    if k == "classes":
        p = QgsProcessingParameterEnum(spec.name, spec.label, list(CLASSES), True, list(default),
                                       False, True)
    elif k in ("rules", "strings", "fractions"):
        p = QgsProcessingParameterString(spec.name, spec.label, "", k == "rules", True)
    elif k == "choice":
        p = QgsProcessingParameterEnum(spec.name, spec.label, list(meta["choices"]), False,
                                       default, optional(field), True)
    elif k == "crs":
        p = QgsProcessingParameterCrs(spec.name, spec.label, None, True)
    elif k == "point":
        # a default of (0, 0) is the engine's "not placed": leave the widget empty
        p = QgsProcessingParameterPoint(spec.name, spec.label, None, True)
    elif k == "bool":
        p = QgsProcessingParameterBoolean(spec.name, spec.label, default)
    elif k in ("int", "float"):
        number = QgsProcessingParameterNumber.Integer if k == "int" else \
            QgsProcessingParameterNumber.Double
        p = QgsProcessingParameterNumber(spec.name, spec.label, number, default,
                                         optional(field))
        if k == "float":
            p.setMetadata({"widget_wrapper": {"decimals": 4}})
        if spec.minimum is not None:
            p.setMinimum(spec.minimum)
        if spec.maximum is not None:
            p.setMaximum(spec.maximum)
    else:
        p = QgsProcessingParameterString(spec.name, spec.label, default or "", False,
                                         optional(field))
    p.setHelp(field_help(field))
    if spec.advanced:
        p.setFlags(p.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
    return p


def ordered(fields: Iterable[str]) -> list[str]:
    """The given fields in dialog order, each once; fields the engine lacks are dropped."""
    wanted = set(fields)
    return [s.field for s in SPECS if s.field in wanted]


def parse_layer_mapping(text: str) -> list[tuple[str, str]]:
    rules = []
    for part in re.split(r"[;\n]+", text or ""):
        if part.strip():
            try:
                rules.append(parse_layer_rule(part.strip()))
            except ValueError as exc:
                raise QgsProcessingException(
                    str(exc).replace("--layer", BY_FIELD["layers"].label)) from None
    return rules


def parse_fractions(text: str, label: str) -> list[tuple[str, float]]:
    """CLASS=FRACTION items separated by ';' or new lines (per-class coverage targets)."""
    out = []
    for part in re.split(r"[;\n]+", text or ""):
        if not part.strip():
            continue
        cls, _, value = part.partition("=")
        try:
            fraction = float(value.strip().replace(",", "."))
        except ValueError:
            fraction = -1.0
        cls = cls.strip().lower()
        if cls not in CLASSES or not 0.0 < fraction <= 1.0:
            raise QgsProcessingException(
                f"{label}: {part.strip()!r} is not CLASS=FRACTION (a class of {', '.join(CLASSES)}"
                " and a fraction above 0 and at most 1), for example wall=0.9")
        out.append((cls, fraction))
    return out


def _num(v: float) -> str:
    return repr(float(v))


def _given(parameters: dict, name: str) -> bool:
    return parameters.get(name) not in (None, "")


def config_args(alg: QgsProcessingAlgorithm, parameters: dict, context: QgsProcessingContext,
                fields: Iterable[str], plan_crs: QgsCoordinateReferenceSystem,
                ) -> list[str]:
    """Engine options for the fields an algorithm shows; only values that differ from the
    engine's defaults, so the command in the log stays readable.

    Points (start, origin, inside) are reprojected into the plan's CRS.
    """
    args: list[str] = []
    for field in fields:
        spec = BY_FIELD[field]
        if field in ("units", "crs"):
            continue  # handled with the input, which knows whether it is a drawing
        cli = FIELDS[field].metadata["cli"]
        default = getattr(DEFAULTS, field)
        k = kind(field)
        if k == "classes":
            value = tuple(alg.parameterAsEnumStrings(parameters, spec.name, context))
            if not value and field == "targets":
                raise QgsProcessingException(f"{spec.label}: choose at least one element class")
            if value != tuple(default):
                args += [cli, ",".join(value)]
        elif k == "rules":
            for cls, pattern in parse_layer_mapping(
                    alg.parameterAsString(parameters, spec.name, context)):
                args += [cli, f"{cls}={pattern}"]
        elif k == "fractions":
            for cls, fraction in parse_fractions(
                    alg.parameterAsString(parameters, spec.name, context), spec.label):
                args += [cli, f"{cls}={_num(fraction)}"]
        elif k == "strings":
            items = [i.strip() for i in re.split(r"[;\n]+", alg.parameterAsString(
                parameters, spec.name, context) or "") if i.strip()]
            if "repeatable" in FIELDS[field].metadata["help"]:
                for item in items:  # an option given once per value (--where A --where B)
                    args += [cli, item]
            elif items:
                args += [cli, ",".join(items)]
        elif k == "choice":
            value = alg.parameterAsEnumString(parameters, spec.name, context)
            if value and value != default:
                args += [cli, value]
        elif k == "point":
            if not _given(parameters, spec.name):
                continue
            # QGIS reprojects a point given in another CRS (a click on the map) to the plan's
            point = alg.parameterAsPoint(parameters, spec.name, context, plan_crs)
            args += [cli, _num(point.x()), _num(point.y())]
        elif k == "bool":
            # the engine's flags switch on what is off by default
            if alg.parameterAsBoolean(parameters, spec.name, context) and not default:
                args.append(cli)
        elif k in ("int", "float"):
            if not _given(parameters, spec.name):
                continue
            value = alg.parameterAsInt(parameters, spec.name, context) if k == "int" else \
                alg.parameterAsDouble(parameters, spec.name, context)
            if value != default:
                args += [cli, str(value) if k == "int" else _num(value)]
        else:
            value = alg.parameterAsString(parameters, spec.name, context)
            if value and value != default:
                args += [cli, value]
    return args


def help_html(fields: Iterable[str]) -> str:
    """The parameter part of an algorithm's help: label, meaning, unit and default."""
    rows = [f"<dt><b>{BY_FIELD[f].label}</b></dt><dd>{field_help(f)}</dd>" for f in fields]
    return "<dl>" + "".join(rows) + "</dl>"
