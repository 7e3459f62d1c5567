"""scanplan:viewshed — what each observer sees of the floor plan, one band per observer."""

from __future__ import annotations

from typing import Any

from qgis.core import (
    QgsProcessingContext,
    QgsProcessingFeedback,
    QgsProcessingOutputNumber,
    QgsProcessingParameterRasterDestination,
)

from .base import ScanPlanAlgorithm
from .inputs import PlanInput
from .params import DISCRETISE, VISIBILITY


class ViewshedAlgorithm(ScanPlanAlgorithm):
    NAME = "viewshed"
    DISPLAY = "Scanner viewshed"
    COMMAND = "viewshed"
    FIELDS = DISCRETISE + VISIBILITY
    INTRO = ("What a laser scanner standing at each observer point sees of the floor plan "
             "(method § 2.4): rays are traced on the occupancy raster up to the maximum "
             "range, and stop at the first cell taken by an element that blocks the line of "
             "sight. Like GDAL's viewshed, but on the floor plan and with the scanner's "
             "range. The raster has one band per observer, in feature order: 1 visible, "
             "0 not visible, 255 outside the plan (no data).")

    def addExtraInputs(self) -> None:
        self.addPointsInput("OBSERVERS", "Observer points (scanner positions)",
                            "Scanner positions; each gives one band of the output, in "
                            "feature order.")

    def addOutputs(self) -> None:
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", "Viewshed"))
        self.addOutput(QgsProcessingOutputNumber("N_OBSERVERS", "Number of observers (bands)"))

    def engineInputs(self, parameters: dict, context: QgsProcessingContext,
                     feedback: QgsProcessingFeedback, plan: PlanInput, workdir: str,
                     ) -> list[str]:

        uri = self.points_input(parameters, "OBSERVERS", context, feedback, plan, workdir,
                                "observers")
        return ["--observers", uri]

    def engineOutput(self, out: str) -> str:
        return out + ".tif"

    def collect(self, parameters: dict, context: QgsProcessingContext,
                feedback: QgsProcessingFeedback, plan: PlanInput, out: str) -> dict[str, Any]:
        from qgis.core import QgsRasterLayer

        dest = self.collectRaster(parameters, context, out, "viewshed", "Viewshed")
        bands = QgsRasterLayer(dest, "viewshed", "gdal").bandCount()
        return {"OUTPUT": dest, "N_OBSERVERS": bands}
