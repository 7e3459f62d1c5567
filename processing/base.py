"""The base of every scanplan algorithm: plan inputs, engine parameters, one engine run."""

from __future__ import annotations

import os
import shutil
import tempfile
from typing import Any

from qgis.core import (
    QgsProcessing,
    QgsProcessingAlgorithm,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProcessingParameterFeatureSource,
    QgsProcessingUtils,
)
from qgis.PyQt.QtGui import QIcon

from . import engine
from .inputs import (
    CLASS_LAYERS,
    GRID,
    INPUT,
    PLAN_FILE,
    PlanInput,
    input_parameters,
    prepare_plan,
)
from .outputs import copy_file, style_output
from .params import (
    INPUT_FIELDS,
    config_args,
    help_html,
    in_dialog_terms,
    make_parameter,
    ordered,
)

ICONS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "icons")

REFERENCE = ("Method: L. Díaz-Vilariño, E. Frías, J. Balado, H. González-Jorge (2019), "
             "<i>Scan planning and route optimization for control of execution of as-designed "
             "BIM</i>, ISPRS Int. Arch. Photogramm. Remote Sens. Spatial Inf. Sci. "
             "XLII-4/W10.")

INPUT_HELP = ("<p><b>Floor plan</b>: a DXF drawing (one CAD layer per element type, mapped "
              "by name: walls, columns, doors, stairs, floor, rooms, or the rules in "
              "'Layer mapping'), a layer with a class field, one layer per element type, an "
              "occupancy grid (GeoTIFF, occupied cells are walls), or a file the engine reads "
              "itself (an IFC building model, a ROS map). "
              "Layers may be in any projected CRS; outputs are written in the floor plan's "
              "CRS. All lengths are metres, whatever the CRS's unit.</p>")


#: plans QGIS cannot open as a layer: they go in PLAN_FILE
ENGINE_FILES = (".ifc", ".yaml", ".yml")


def icon(name: str) -> QIcon:
    return QIcon(os.path.join(ICONS, f"{name}.svg"))


class ScanPlanAlgorithm(QgsProcessingAlgorithm):
    """Writes the plan's inputs, runs ``scanplan COMMAND``, hands its files to QGIS."""

    NAME = ""
    DISPLAY = ""
    COMMAND = ""
    GROUP = "steps"
    INTRO = ""
    #: PlanConfig fields this algorithm shows, besides the input group
    FIELDS: tuple[str, ...] = ()

    # --- identity -------------------------------------------------------------------
    def name(self) -> str:
        return self.NAME

    def displayName(self) -> str:
        return self.DISPLAY

    def group(self) -> str:
        return {"plan": "Scan planning", "steps": "Scan planning, step by step"}[self.GROUP]

    def groupId(self) -> str:
        return self.GROUP

    def icon(self) -> QIcon:
        return icon(self.NAME)

    def createInstance(self) -> ScanPlanAlgorithm:
        return type(self)()

    def tags(self) -> list[str]:
        return ["scan", "laser", "tls", "lidar", "bim", "floor plan", "scanner", "station",
                "scan-to-bim", "construction", "route", "viewshed", "visibility", "robot"]

    def shownFields(self) -> list[str]:
        return ordered(self.FIELDS)

    def shortHelpString(self) -> str:
        return (f"<p>{self.INTRO}</p>{INPUT_HELP}" + self.extraHelp()
                + help_html(self.shownFields() + list(INPUT_FIELDS))
                + f"<p>{REFERENCE}</p>"
                + "<p>The engine runs in its own Python environment; see the plugin's "
                  "README if the algorithm says it is missing.</p>")

    def extraHelp(self) -> str:
        return ""

    # --- parameters -----------------------------------------------------------------
    def initAlgorithm(self, config: dict | None = None) -> None:
        # Dialog order: the plan (drawing or layer, its class field, the layer mapping), the
        # algorithm's other inputs, the method's main settings, the per-class layers, then
        # the advanced settings. Most plans come as one drawing, so what a surveyor sets
        # first comes first.
        params = input_parameters()
        self.addParameter(params[0])  # INPUT
        self.addParameter(params[1])  # CLASS_FIELD
        self.addParameter(make_parameter("layers"))
        self.addParameter(params[2])  # GRID
        self.addParameter(params[3])  # PLAN_FILE
        self.addExtraInputs()
        made = [make_parameter(f) for f in self.shownFields() + ordered(INPUT_FIELDS)
                if f != "layers"]
        advanced = [p for p in made if p.flags() & p.FlagAdvanced]
        for p in made:
            if p not in advanced:
                self.addParameter(p)
        for p in params[4:]:  # one layer per class
            self.addParameter(p)
        for p in advanced:
            self.addParameter(p)
        self.addOutputs()

    def addExtraInputs(self) -> None:
        """Inputs besides the plan (candidates, stations, observers)."""

    def addOutputs(self) -> None:
        raise NotImplementedError

    def checkParameterValues(self, parameters: dict, context: QgsProcessingContext,
                             ) -> tuple[bool, str]:
        given = [n for n, _, _ in CLASS_LAYERS if parameters.get(n) not in (None, "")]
        value = parameters.get(INPUT)
        if isinstance(value, str) and value.lower().endswith(ENGINE_FILES):
            # QGIS cannot open these as layers; the engine reads them itself
            return False, (f"{os.path.basename(value)} is a file the engine reads itself (an "
                           "IFC model or a ROS map): give it as 'Floor plan file (IFC model, "
                           "ROS map, …)' (PLAN_FILE), not as the floor plan layer.")
        if parameters.get(GRID) not in (None, "") or parameters.get(PLAN_FILE) not in (None, ""):
            return super().checkParameterValues(parameters, context)
        if parameters.get(INPUT) in (None, "") and not given:
            return False, ("Give a floor plan (a DXF drawing or a layer with a class field), "
                           "or a walls or floor outline layer.")
        if parameters.get(INPUT) in (None, "") and not {"WALLS", "FLOOR"} & set(given):
            return False, "A plan needs a walls layer or a floor outline layer."
        return super().checkParameterValues(parameters, context)

    # --- running --------------------------------------------------------------------
    def processAlgorithm(self, parameters: dict, context: QgsProcessingContext,
                         feedback: QgsProcessingFeedback) -> dict[str, Any]:
        engine.check_python()  # fail before writing anything when the engine is missing
        workdir = tempfile.mkdtemp(prefix="scanplan_", dir=QgsProcessingUtils.tempFolder())
        try:
            plan = self.planInput(parameters, context, feedback, workdir)
            if plan.crs.isValid() and plan.crs.isGeographic():
                feedback.reportError("scanplan: the floor plan is in a geographic CRS "
                                     f"({plan.crs.authid()}); the engine computes in its UTM "
                                     "zone and writes the outputs there.", False)
            extra = self.engineInputs(parameters, context, feedback, plan, workdir)
            out = os.path.join(workdir, "out")
            args = [plan.path, *extra, "-o", self.engineOutput(out), *plan.args,
                    *config_args(self, parameters, context, self.engineFields(), plan.crs)]
            try:
                summary = engine.run_engine(self.COMMAND, args, feedback)
            except QgsProcessingException as exc:
                raise QgsProcessingException(in_dialog_terms(str(exc))) from None
            for line in summary.splitlines():
                # the engine's own folder is a temporary one: QGIS lists the real outputs
                if line.strip() and out not in line and not line.strip().startswith("outputs"):
                    feedback.pushInfo(line.rstrip())
            if feedback.isCanceled():
                raise QgsProcessingException("scanplan: cancelled")
            return self.collect(parameters, context, feedback, plan, out)
        finally:
            shutil.rmtree(workdir, ignore_errors=True)

    def planInput(self, parameters: dict, context: QgsProcessingContext,
                  feedback: QgsProcessingFeedback, workdir: str) -> PlanInput:
        """The floor plan the engine reads (the plan inputs resolved into one file)."""
        return prepare_plan(self, parameters, context, feedback, workdir)

    def engineFields(self) -> list[str]:
        """PlanConfig fields whose values go to the engine as options."""
        return self.shownFields() + ordered(INPUT_FIELDS)

    def engineInputs(self, parameters: dict, context: QgsProcessingContext,
                     feedback: QgsProcessingFeedback, plan: PlanInput, workdir: str,
                     ) -> list[str]:
        """Engine arguments for the extra inputs (written into ``workdir``)."""
        return []

    def engineOutput(self, out: str) -> str:
        """The engine's -o: a folder by default; a file for single-file commands."""
        return out

    def collect(self, parameters: dict, context: QgsProcessingContext,
                feedback: QgsProcessingFeedback, plan: PlanInput, out: str) -> dict[str, Any]:
        """Copy the engine's files to the user's destinations; return the results."""
        raise NotImplementedError

    def addPointsInput(self, name: str, label: str, help_text: str) -> None:
        """A point layer input (candidates, stations, observers)."""
        p = QgsProcessingParameterFeatureSource(name, label, [QgsProcessing.TypeVectorPoint])
        p.setHelp(f"{help_text} Reprojected to the floor plan's CRS.")
        self.addParameter(p)

    def collectRaster(self, parameters: dict, context: QgsProcessingContext, out: str,
                      style: str, title: str) -> str:
        """The engine's raster copied to the OUTPUT destination and styled; its path."""
        dest = self.parameterAsOutputLayer(parameters, "OUTPUT", context)
        copy_file(out + ".tif", dest)
        style_output(context, dest, style, title)
        return dest

    def points_input(self, parameters: dict, name: str, context: QgsProcessingContext,
                     feedback: QgsProcessingFeedback, plan: PlanInput, workdir: str,
                     layer_name: str) -> str:
        from .inputs import write_points

        src = self.parameterAsSource(parameters, name, context)
        if src is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, name))
        uri, n = write_points(os.path.join(workdir, f"{layer_name}.gpkg"), layer_name, src,
                              plan.crs, context, feedback)
        if n == 0:
            raise QgsProcessingException(f"scanplan: {self.parameterDefinition(name).description()}"
                                         " holds no points")
        feedback.pushInfo(f"{self.parameterDefinition(name).description()}: {n} points")
        return uri
