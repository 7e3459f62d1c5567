"""scanplan:tour — the shortest drivable route through given stations."""

from __future__ import annotations

import os
from typing import Any

from qgis.core import (
    QgsProcessing,
    QgsProcessingContext,
    QgsProcessingFeedback,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
)

from .base import ScanPlanAlgorithm
from .inputs import PlanInput
from .outputs import copy_file, copy_to_sink, read_report, style_output
from .params import DISCRETISE, ROUTE_FIELDS


class TourAlgorithm(ScanPlanAlgorithm):
    NAME = "tour"
    DISPLAY = "Plan the tour through stations"
    COMMAND = "tour"
    FIELDS = DISCRETISE + ROUTE_FIELDS
    INTRO = ("Orders the given scan stations into the shortest open route (it does not "
             "return to its start) and draws each leg as the path the platform can drive "
             "(method § 2.6): a navigation grid keeps the platform radius from every "
             "obstacle and passes through doors; Dijkstra gives the distances between "
             "stations and an ant colony system (Dorigo 1997) the visiting order.")

    def addExtraInputs(self) -> None:
        self.addPointsInput("STATIONS", "Scan stations",
                            "The stations to visit, for example the output of 'Select scan "
                            "stations'.")

    def addOutputs(self) -> None:
        self.addParameter(QgsProcessingParameterFeatureSink(
            "OUTPUT", "Scan route", QgsProcessing.TypeVectorLine))
        self.addParameter(QgsProcessingParameterFeatureSink(
            "ORDERED_STATIONS", "Stations in visiting order", QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT", "Report (JSON)", "JSON files (*.json)", None, True, False))
        self.addOutput(QgsProcessingOutputNumber("ROUTE_LENGTH", "Route length (m)"))

    def engineInputs(self, parameters: dict, context: QgsProcessingContext,
                     feedback: QgsProcessingFeedback, plan: PlanInput, workdir: str,
                     ) -> list[str]:
        return ["--stations", self.points_input(parameters, "STATIONS", context, feedback,
                                                plan, workdir, "stations")]

    def collect(self, parameters: dict, context: QgsProcessingContext,
                feedback: QgsProcessingFeedback, plan: PlanInput, out: str) -> dict[str, Any]:
        gpkg = os.path.join(out, "plan.gpkg")
        results: dict[str, Any] = {}
        dest, _ = copy_to_sink(self, parameters, context, "ORDERED_STATIONS", gpkg,
                               "scan_positions", plan.crs, feedback)
        style_output(context, dest, "stations", "Stations in visiting order")
        results["ORDERED_STATIONS"] = dest
        report = read_report(out)
        if report.get("route", {}).get("legs_m"):
            dest, _ = copy_to_sink(self, parameters, context, "OUTPUT", gpkg, "route",
                                   plan.crs, feedback)
        else:  # one station: an empty route, still a valid layer for the next step
            dest = self.empty_route(parameters, context, plan)
        style_output(context, dest, "route", "Scan route")
        results["OUTPUT"] = dest
        dest = self.parameterAsFileOutput(parameters, "REPORT", context)
        if dest:
            results["REPORT"] = copy_file(os.path.join(out, "report.json"), dest)
        results["ROUTE_LENGTH"] = report.get("route_length_m")
        return results

    def empty_route(self, parameters: dict, context: QgsProcessingContext,
                    plan: PlanInput) -> str:
        from qgis.core import QgsField, QgsFields, QgsWkbTypes
        from qgis.PyQt.QtCore import QVariant

        fields = QgsFields()
        for name, kind in (("leg", QVariant.LongLong), ("from_scan", QVariant.LongLong),
                           ("to_scan", QVariant.LongLong), ("length_m", QVariant.Double)):
            fields.append(QgsField(name, kind))
        sink, dest = self.parameterAsSink(parameters, "OUTPUT", context, fields,
                                          QgsWkbTypes.LineString, plan.crs)
        del sink
        return dest
