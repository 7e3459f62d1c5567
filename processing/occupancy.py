"""scanplan:occupancy — the floor plan as an occupancy raster of element classes."""

from __future__ import annotations

from typing import Any

from qgis.core import (
    QgsProcessingContext,
    QgsProcessingFeedback,
    QgsProcessingParameterRasterDestination,
)

from .base import ScanPlanAlgorithm
from .inputs import PlanInput
from .params import DISCRETISE


class OccupancyAlgorithm(ScanPlanAlgorithm):
    NAME = "occupancy"
    DISPLAY = "Occupancy raster"
    COMMAND = "occupancy"
    FIELDS = DISCRETISE
    INTRO = ("Rasterises the floor plan (method § 2.1–2.2): every element is sampled into "
             "points one discretisation step apart, and each occupancy cell takes the class "
             "of the element points in it. Cell values: 0 free floor, 1 wall, 2 column, "
             "3 door, 4 window, 5 stair, 6 beam, 7 obstacle, 8 floor, 9 room, 255 outside "
             "the plan (no data). This is the raster the scanner's lines of sight are traced "
             "on; the cell size must be coarser than the step, so that walls have no holes.")

    def addOutputs(self) -> None:
        self.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", "Occupancy raster"))

    def engineOutput(self, out: str) -> str:
        return out + ".tif"

    def collect(self, parameters: dict, context: QgsProcessingContext,
                feedback: QgsProcessingFeedback, plan: PlanInput, out: str) -> dict[str, Any]:
        return {"OUTPUT": self.collectRaster(parameters, context, out, "occupancy",
                                             "Occupancy")}
