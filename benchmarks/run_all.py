"""`make bench`: every benchmark, side by side on this machine, into bench/RESULTS.md.

Runs, each in its own interpreter and within a time limit:

1. ``bench_sample.py``: the sample's stage times, cold (numba compiling) and warm;
2. ``bench_visibility.py``: our ray caster against GDAL's viewshed, time and agreement with
   exact vector line of sight;
3. ``bench_scaling.py``: time and peak memory of every stage on synthetic floors of about
   300, 3,000 and 30,000 m², the growth exponents, and greedy against exact selection;
4. ``bench_routes.py``: ACS + 2-opt + iterated local search against Held-Karp, LKH and
   OR-Tools.

Writes bench/RESULTS.md (machine, commands, each table) and prints it. A part that fails
or runs out of time leaves a note in its place; the rest still run.

    python benchmarks/run_all.py [--quick] [--only sample visibility scaling routes]
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import HERE, ROOT, log, machine, run_child, versions

PY = sys.executable


def parts(quick: bool) -> list[tuple[str, str, list[str], float]]:
    """(key, title, argv after the script, time limit s)."""
    if quick:
        return [
            ("sample", "bench_sample.py", ["--runs", "1"], 300),
            ("visibility", "bench_visibility.py", ["--large-area", "3000", "--runs", "1",
                                                   "--max-timed", "2000", "--max-exact", "100"],
             300),
            ("scaling", "bench_scaling.py", ["--sizes", "300", "1000", "3000",
                                             "--time-limit", "10", "--route-budget", "30"],
             600),
            ("routes", "bench_routes.py", ["--floors", "300"], 600),
            ("ifc", "bench_ifc.py", [], 300),
        ]
    return [
        ("sample", "bench_sample.py", ["--runs", "3"], 600),
        ("visibility", "bench_visibility.py", ["--large-area", "30000"], 900),
        ("scaling", "bench_scaling.py", ["--sizes", "300", "3000", "30000", "--time-limit",
                                         "60", "--route-budget", "90"], 1800),
        ("routes", "bench_routes.py", ["--floors", "300", "3000"], 900),
        ("ifc", "bench_ifc.py", [], 300),
    ]


def git_state() -> str:
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=ROOT, capture_output=True, text=True).stdout.strip()
        return f"{head}{' with uncommitted changes' if dirty else ''}" if head else "unknown"
    except OSError:
        return "unknown"


def gdal_version() -> str:
    try:
        r = subprocess.run(["/usr/bin/python3", "-c",
                            "from osgeo import gdal; print(gdal.__version__)"],
                           capture_output=True, text=True, timeout=60)
        return r.stdout.strip() or "not installed for /usr/bin/python3"
    except (OSError, subprocess.TimeoutExpired):
        return "not installed"


def warm_up() -> None:
    """Fill numba's cache so that the timed runs are warm (the sample part times cold
    runs on a cache of its own)."""
    code = ("from scanplan_qgis.pipeline import plan; from scanplan_qgis.config import "
            "PlanConfig; from scanplan_qgis.sample.synthetic import office; "
            "plan(office(300).floorplan(), PlanConfig())")
    rc, _, err, t = run_child([PY, "-c", code], 900)
    log(f"warm-up: {t:.1f} s" + (f" (failed: {err.strip().splitlines()[-1:]})" if rc else ""))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="smaller floors and fewer runs (a smoke test, minutes)")
    ap.add_argument("--only", nargs="+", choices=["sample", "visibility", "scaling", "routes"])
    ap.add_argument("--out", default=str(ROOT / "bench" / "RESULTS.md"))
    args = ap.parse_args()

    t_all = time.perf_counter()
    info = machine()
    ver = versions()
    ver["GDAL (system Python)"] = gdal_version()
    warm_up()
    sections: list[str] = []
    commands: list[str] = []
    ran: dict[str, float] = {}
    headline: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        for key, script, argv, limit in parts(args.quick):
            if args.only and key not in args.only:
                continue
            md = Path(tmp) / f"{key}.md"
            cmd = [PY, str(HERE / script), *argv]
            if key != "sample":
                cmd += ["--md", str(md)]
            shown = " ".join(["python", f"benchmarks/{script}", *argv])
            commands.append(shown)
            log(f"== {key}: {shown}")
            load0 = os.getloadavg()[0]
            rc, out, err, wall = run_child(cmd, limit)
            load1 = os.getloadavg()[0]
            ran[key] = wall
            for line in err.strip().splitlines()[-3:]:
                log(f"   {line}")
            if key == "sample":
                headline += [f"sample, warm: {ln}" for ln in out.splitlines()
                             if ln.startswith("visibility + selection")]
                body = ("## The sample: cold and warm\n\nEach run a fresh interpreter; cold = "
                        "an empty numba cache (compilation included), warm = the median of "
                        f"the warm runs.\n\n```\n{out.strip()}\n```\n")
            elif md.exists():
                body = md.read_text()
                hl = Path(str(md) + ".json")
                if hl.exists():
                    headline += json.loads(hl.read_text()).get("headline", [])
            else:
                body = f"## {key}\n\n(no result)\n"
            if rc:
                why = (f"stopped after its time limit of {limit:.0f} s" if rc == -9 else
                       f"failed (exit {rc}): "
                       + " | ".join(err.strip().splitlines()[-3:])[:500])
                body += f"\n**This part {why}.**\n"
            sections.append(body + f"\n_(part took {wall:.0f} s; 1-minute load average "
                            f"{load0:.2f} before, {load1:.2f} after)_\n")

    total = time.perf_counter() - t_all
    head = [
        "# scanplan benchmarks", "",
        f"Written by `make bench` (`python benchmarks/run_all.py{' --quick' if args.quick else ''}`) "
        f"on {dt.datetime.now().strftime('%Y-%m-%d %H:%M')}, commit {git_state()}, in "
        f"{total / 60:.1f} min. Benchmarks, not tests: this machine is shared and noisy, so "
        "each comparison runs side by side in one run and is reported as a ratio.", "",
        "## Machine", "",
        "| | |", "| --- | --- |"]
    head += [f"| {k} | {v} |" for k, v in info.items()]
    head += [f"| {k} | {v} |" for k, v in ver.items()]
    head += ["", "Other sessions may run tests on this machine at the same time: each part "
             "gives the load average around it, and the comparisons are side by side.", ""]
    if headline:
        head += ["## Headline", ""] + [f"- {h}" for h in headline] + [""]
    head += ["## Commands", "", "```"] + commands + ["```", ""]
    text = "\n".join(head) + "\n" + "\n".join(sections)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    (out.parent / "timings.json").write_text(json.dumps(
        {"parts_s": ran, "total_s": total, "machine": info, "versions": ver}, indent=1))
    print(text)
    log(f"wrote {out} ({total / 60:.1f} min)")


if __name__ == "__main__":
    main()
