"""scanplan:select — the fewest stations, among given candidates, reaching the coverage."""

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
    QgsProcessingParameterRasterDestination,
)

from .base import ScanPlanAlgorithm
from .inputs import PlanInput
from .outputs import copy_file, copy_to_sink, plan_file, read_report, style_output
from .params import DISCRETISE, SELECTION, VISIBILITY


class SelectAlgorithm(ScanPlanAlgorithm):
    NAME = "select"
    DISPLAY = "Select scan stations"
    COMMAND = "select"
    FIELDS = DISCRETISE + ("robot_radius", "safety") + VISIBILITY + SELECTION + (
        "nav_obstacles", "nav_resolution", "reachable_only", "start")
    INTRO = ("Chooses the fewest scan stations among the given candidate points that "
             "together see the coverage target of the target elements within the scanner's "
             "range (method § 2.4–2.5). Coverage is measured on target cells: occupancy "
             "cells of the elements to scan. The stations are numbered in the order they "
             "were chosen (scan_id); 'Plan the tour through stations' orders them into a "
             "route.")

    def addExtraInputs(self) -> None:
        self.addPointsInput("CANDIDATES", "Candidate positions",
                            "Points where a station may stand, for example the output of "
                            "'Candidate scan positions' or your own.")

    def addOutputs(self) -> None:
        self.addParameter(QgsProcessingParameterFeatureSink(
            "OUTPUT", "Scan stations", QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFeatureSink(
            "TARGETS", "Target cells", QgsProcessing.TypeVectorPoint, None, True, False))
        self.addParameter(QgsProcessingParameterRasterDestination(
            "COVERAGE_MAP", "Coverage raster", None, True, True))
        self.addParameter(QgsProcessingParameterFileDestination(
            "REPORT", "Report (JSON)", "JSON files (*.json)", None, True, False))
        self.addOutput(QgsProcessingOutputNumber("N_STATIONS", "Number of stations"))
        self.addOutput(QgsProcessingOutputNumber("COVERAGE_ACHIEVED",
                                                 "Coverage achieved (fraction)"))

    def engineInputs(self, parameters: dict, context: QgsProcessingContext,
                     feedback: QgsProcessingFeedback, plan: PlanInput, workdir: str,
                     ) -> list[str]:
        return ["--candidates", self.points_input(parameters, "CANDIDATES", context, feedback,
                                                  plan, workdir, "candidates")]

    def collect(self, parameters: dict, context: QgsProcessingContext,
                feedback: QgsProcessingFeedback, plan: PlanInput, out: str) -> dict[str, Any]:
        gpkg = os.path.join(out, "plan.gpkg")
        results: dict[str, Any] = {}
        dest, n = copy_to_sink(self, parameters, context, "OUTPUT", gpkg, "scan_positions",
                               plan.crs, feedback)
        style_output(context, dest, "stations", "Scan stations")
        results["OUTPUT"] = dest
        dest, _ = copy_to_sink(self, parameters, context, "TARGETS", gpkg, "targets",
                               plan.crs, feedback)
        if dest:
            style_output(context, dest, "targets", "Target cells")
            results["TARGETS"] = dest
        dest = self.parameterAsOutputLayer(parameters, "COVERAGE_MAP", context)
        if dest:
            copy_file(plan_file(out, "coverage.tif"), dest)
            style_output(context, dest, "coverage", "Coverage")
            results["COVERAGE_MAP"] = dest
        dest = self.parameterAsFileOutput(parameters, "REPORT", context)
        if dest:
            results["REPORT"] = copy_file(os.path.join(out, "report.json"), dest)
        report = read_report(out)
        results["N_STATIONS"] = n
        results["COVERAGE_ACHIEVED"] = report.get("coverage", {}).get("all")
        return results
