"""Scaling of every stage with floor area, and greedy against exact station selection.

Each run is a fresh interpreter planning one floor (the bundled sample, or a synthetic
office of ``scanplan_qgis.sample.synthetic`` at about 300, 3,000 and 30,000 m²) with the
default PlanConfig (0.5 m grid, 5 m range, 0.05 m cells) and one selector. Per stage it
reports the time (the pipeline's own timings) and the peak resident memory (ru_maxrss when
the stage raised the process's peak, else the highest RSS a 10 ms sampler saw in it), then
fits the growth exponent of time and memory against area (the slope on log-log axes).

A route stage that runs past ``--route-budget`` is stopped; the run then reports the
stage as unfinished, with what had finished inside it. The exact selector runs with
``--time-limit``; on the largest floor it runs without the route stage (its route is the
greedy run's).

    python benchmarks/bench_scaling.py [--sizes 300 3000 30000] [--md OUT.md] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import threading
import time
from pathlib import Path

from _common import GIB, MIB, SAMPLE, StageMemory, fmt, log, maxrss_bytes, run_child, slope, table

TAG = "@@"


# --- child: one plan in this process ------------------------------------------------------
def child(args) -> None:
    mem = StageMemory()
    t_start = time.perf_counter()

    def emit(**kw):
        print(TAG + json.dumps(kw), flush=True)


    import scanplan_qgis.pipeline as P
    from scanplan_qgis.config import PlanConfig

    emit(event="import", time=time.perf_counter() - t_start, peak_rss=maxrss_bytes())
    # instrument the route stage: time its parts, keep the navigation for the estimate
    seen: dict = {"nav": None, "n_points": None, "parts": {}}

    def wrap(name):
        fn = getattr(P, name, None)
        if fn is None:
            return

        def timed(*a, **k):
            t0 = time.perf_counter()
            try:
                out = fn(*a, **k)
            finally:
                seen["parts"][name] = seen["parts"].get(name, 0.0) + time.perf_counter() - t0
            if name == "navigation":
                seen["nav"] = out
            return out

        setattr(P, name, timed)

    for name in ("navigation", "distances", "taut_legs", "best_route", "leg", "station_leg"):
        wrap(name)

    # and the exact selector's steps, each reported as it ends (a stopped run shows them)
    import scanplan_qgis.selection as S
    from scanplan_qgis import solver

    def wrap_step(mod, name, label):
        fn = getattr(mod, name, None)
        if fn is None:
            return

        def timed(*a, **k):
            t0 = time.perf_counter()
            out = fn(*a, **k)
            if steps_on:
                emit(event="step", step=label, time=time.perf_counter() - t0,
                     peak_rss=maxrss_bytes())
            return out

        setattr(mod, name, timed)

    steps_on = [True]
    if args.selector != "greedy":
        wrap_step(S, "weighted_cells", "weighted_cells()")
        wrap_step(S, "_dominated", "dominated candidates")
        wrap_step(solver, "solve", "HiGHS (hard deadline)")

    route_timer: list[threading.Timer] = []

    def on_route_timeout():
        emit(event="route_timeout", budget=args.route_budget, parts=seen["parts"],
             peak_rss=maxrss_bytes(), **(seen.get("probe") or {}))
        os._exit(0)

    began: dict[str, float] = {}

    def progress(stage, fraction, message):
        if fraction == 0.0:
            began[stage] = time.perf_counter()
            mem.begin(stage)
            if stage == "route" and args.route_budget:
                t = threading.Timer(args.route_budget, on_route_timeout)
                t.daemon = True
                t.start()
                route_timer.append(t)
        elif fraction == 1.0:
            emit(event="stage", stage=stage, message=message,
                 duration=time.perf_counter() - began.get(stage, t_start), **mem.end())

    t0 = time.perf_counter()
    if args.floor == "sample":
        source, area = str(SAMPLE), None
    else:
        from scanplan_qgis.sample.synthetic import office

        of = office(float(args.floor), seed=args.seed)
        source, area = of.floorplan(), of.area
    t_build = time.perf_counter() - t0
    cfg = PlanConfig(selector=args.selector, selector_time_limit=args.time_limit)
    t0 = time.perf_counter()
    r = P.plan(source, cfg, progress=progress, route=not args.no_route)
    total = time.perf_counter() - t0
    for t in route_timer:
        t.cancel()
    s = r.selection
    area = area if area is not None else float(r.plan.floor.area)
    steps_on.clear()  # the LP bound below is the benchmark's, not the selector's
    lp = _lp_bound(r.visibility.matrix, s.goal, args.time_limit) if args.lp else None
    emit(event="done", timings=r.timings, total=total, build=t_build, area=area,
         n_candidates=int(r.n_candidates), n_targets=int(r.grid.n_targets),
         raster=list(r.grid.shape), nnz=int(r.visibility.matrix.nnz),
         nav_nodes=int(r.navigation.graph.shape[0]), n_stations=int(len(s.stations)),
         coverage=float(s.coverage), method=s.method, greedy_count=int(s.greedy_count),
         backtracked=s.backtracked_count, exact_count=s.exact_count,
         lower_bound=s.lower_bound, exact_status=s.exact_status,
         exact_time=float(s.exact_time_s), gap=s.gap, routed=bool(r.routed),
         route_length=float(r.route_length) if r.routed else None,
         route_method=r.tour.method if r.tour is not None else None,
         route_gap=r.tour.gap if r.tour is not None else None,
         route_parts=seen["parts"], peak_rss=maxrss_bytes(), lp=lp)
    mem.stop()


def _lp_bound(matrix, goal: int, time_limit: float) -> dict:
    """The linear relaxation of the selection's integer programme (same weighted model):
    a lower bound on the stations, cheap where the integer programme is not."""
    import numpy as np
    from scipy import sparse
    from scipy.optimize import linprog

    from scanplan_qgis.selection import weighted_cells

    t0 = time.perf_counter()
    inc, w = weighted_cells(matrix)
    n, g = matrix.shape[0], len(w)
    a = sparse.vstack([sparse.hstack([-inc, sparse.identity(g)]),
                       sparse.csr_matrix(np.concatenate([np.zeros(n), -w])[None, :])]).tocsr()
    b = np.concatenate([np.zeros(g), [-goal]])
    res = linprog(np.concatenate([np.ones(n), np.zeros(g)]), A_ub=a, b_ub=b, bounds=(0, 1),
                  method="highs", options={"time_limit": float(time_limit)})
    return {"bound": float(res.fun) if res.status == 0 else None, "status": res.message[:80],
            "groups": int(g), "time": time.perf_counter() - t0}


# --- parent -------------------------------------------------------------------------------
def run_one(floor: str, selector: str, *, no_route=False, route_budget=150.0,
            time_limit=60.0, timeout=600.0, seed=0, lp=False) -> dict:
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", floor, selector,
           "--route-budget", str(route_budget), "--time-limit", str(time_limit),
           "--seed", str(seed)]
    if no_route:
        cmd.append("--no-route")
    if lp:
        cmd.append("--lp")
    log(f"scaling: {floor} {selector}{' (no route)' if no_route else ''} ...")
    rc, out, err, wall = run_child(cmd, timeout)
    res: dict = {"floor": floor, "selector": selector, "no_route": no_route, "rc": rc,
                 "wall": wall, "stages": {}, "events": []}
    for line in out.splitlines():
        if not line.startswith(TAG):
            continue
        ev = json.loads(line[len(TAG):])
        res["events"].append(ev)
        if ev["event"] == "stage":
            res["stages"][ev["stage"]] = ev
        elif ev["event"] == "step":
            res.setdefault("steps", []).append(ev)
        elif ev["event"] in ("done", "route_timeout", "import", "probe"):
            res[ev["event"]] = ev
    if rc not in (0,) or ("done" not in res and "route_timeout" not in res):
        res["error"] = (err.strip().splitlines() or [f"exit {rc}"])[-1][:300]
        if rc == -9:
            res["error"] = f"stopped after {timeout:.0f} s (time limit of the run)"
    log(f"scaling: {floor} {selector}: {wall:.1f} s"
        + (f", {res['error']}" if "error" in res else ""))
    return res


STAGE_ORDER = ("read", "discretise", "candidates", "visibility", "navigation", "selection",
               "route")


def _stage_names(runs) -> list[str]:
    names = []
    for r in runs:
        for ev in r["events"]:
            if ev["event"] == "stage" and ev["stage"] not in names:
                names.append(ev["stage"])
    return sorted(names, key=lambda n: (STAGE_ORDER.index(n) if n in STAGE_ORDER else 99, n))


def _times(r) -> dict[str, float]:
    """Seconds per stage: the pipeline's timings, or the stage events of a stopped run."""
    if r and "done" in r:
        return dict(r["done"]["timings"])
    return {k: ev["duration"] for k, ev in (r or {}).get("stages", {}).items()}


def _exp(areas, values) -> str:
    ok = [(a, v) for a, v in zip(areas, values, strict=True) if v]
    k = slope([a for a, _ in ok], [v for _, v in ok])
    return f"{k:.2f}" if k is not None else "–"


def scaling_section(runs: list[dict], sizes: list[float]) -> tuple[str, list[str]]:
    """The scaling tables and the list of target misses."""
    greedy = [next((r for r in runs if r["floor"] == _key(a) and r["selector"] == "greedy"),
                   None) for a in sizes]
    areas = [((r or {}).get("done") or {}).get("area") or a
             for r, a in zip(greedy, sizes, strict=True)]
    names = _stage_names([r for r in greedy if r])
    rows, mem_rows = [], []
    for st in names:
        ts = [_times(r).get(st) for r in greedy]
        cells = []
        for r, t in zip(greedy, ts, strict=True):
            if t is not None:
                cells.append(fmt(t))
            elif r and st == "route" and "route_timeout" in r:
                rt = r["route_timeout"]
                est = f"; ≈ {fmt(rt['estimate_s'])} est." if rt.get("estimate_s") else ""
                cells.append(f"> {rt['budget']:.0f} (stopped{est})")
            else:
                cells.append("–")
        rows.append([st] + cells + [_exp(areas, ts)])
        ms = [((r or {}).get("stages", {}).get(st) or {}).get("peak_rss") for r in greedy]
        mem_rows.append([st] + [f"{m / MIB:,.0f}" if m else "–" for m in ms] + [_exp(areas, ms)])
    tot, tot_cells, peak = [], [], []
    for r in greedy:
        t = sum(_times(r).values())
        if r and "done" in r:
            tot.append(t)
            tot_cells.append(fmt(t))
            peak.append(r["done"]["peak_rss"])
        elif r and "route_timeout" in r:
            tot.append(None)
            tot_cells.append(f"> {fmt(t + r['route_timeout']['budget'])}")
            peak.append(r["route_timeout"]["peak_rss"])
        else:
            tot.append(None)
            tot_cells.append("–" if not r else f"failed: {r.get('error', '?')}")
            peak.append(None)
    rows.append(["**whole plan**"] + tot_cells + [_exp(areas, tot)])
    mem_rows.append(["**process peak**"] + [f"{m / MIB:,.0f}" if m else "–" for m in peak]
                    + [_exp(areas, peak)])

    facts = []
    for r, a in zip(greedy, areas, strict=True):
        d = (r or {}).get("done")
        if d:
            facts.append([f"{a:,.0f}", f"{d['raster'][1]} x {d['raster'][0]}",
                          fmt(d["n_candidates"]), fmt(d["n_targets"]), fmt(d["nnz"]),
                          fmt(d["nav_nodes"]), f"{d['n_stations']} ({d['coverage']:.3f})",
                          f"{d['route_length']:.1f}" if d.get("route_length") else "–"])
        else:  # a stopped run: what the stages said when they ended
            msg = {e["stage"]: e["message"] for e in (r or {}).get("events", [])
                   if e["event"] == "stage"}

            def grab(stage, pattern, default="–", msg=msg):
                m = re.search(pattern, msg.get(stage, ""))
                return m.group(1) if m else default

            facts.append([
                f"{a:,.0f}", grab("discretise", r"^(\d+ x \d+)"),
                grab("candidates", r"^([\d,]+)"), grab("discretise", r"([\d,]+) targets"),
                grab("visibility", r"^([\d,]+)"), grab("navigation", r"^([\d,]+)"),
                grab("selection", r"^(\d+) stations") + " ("
                + grab("selection", r"coverage ([\d.]+)", "?") + ")", "– (stopped)"])

    misses: list[str] = []
    big = greedy[-1] if greedy else None
    if big and sizes[-1] >= 20000:
        a = areas[-1]
        times = _times(big)
        slow = ", ".join(f"{k} {v:.1f} s" for k, v in sorted(times.items(),
                                                              key=lambda kv: -kv[1])[:3])
        if "done" in big:
            t, p = sum(times.values()), big["done"]["peak_rss"]
            if t > 30:
                misses.append(f"{a:,.0f} m² whole plan {t:.1f} s, {t / 30:.1f}x the 30 s "
                              f"target; slowest stages: {slow}")
        elif "route_timeout" in big:
            rt = big["route_timeout"]
            pre = sum(times.values())
            p = rt["peak_rss"]
            misses.append(
                f"{a:,.0f} m² whole plan > {pre + rt['budget']:.0f} s (target 30 s): the route "
                f"stage was stopped after {rt['budget']:.0f} s; the stages before it took "
                f"{pre:.1f} s ({slow})")
        else:
            p = None
            misses.append(f"{a:,.0f} m² plan failed: {big.get('error')}")
        if p and p > 2 * GIB:
            st, ev = max(big["stages"].items(), key=lambda kv: kv[1]["peak_rss"])
            misses.append(f"{a:,.0f} m² peak memory {p / GIB:.2f} GiB > 2 GiB; reached in the "
                          f"{st} stage ({ev['rss_start'] / GIB:.2f} GiB at its start, "
                          f"{ev['peak_rss'] / GIB:.2f} GiB peak)")

    text = [
        "Time per stage, s (selector greedy; exponent: the log-log slope against area, 1 = "
        "linear):", "",
        table(["stage"] + [f"{a:,.0f} m²" for a in areas] + ["exponent"], rows), "",
        "Peak resident memory of the process by the end of each stage, MiB:", "",
        table(["stage"] + [f"{a:,.0f} m²" for a in areas] + ["exponent"], mem_rows), "",
        table(["area m²", "raster", "candidates", "target cells", "sightlines", "nav nodes",
               "stations (coverage)", "route m"], facts), ""]
    prow = []
    for r, a in zip(greedy, areas, strict=True):
        if not r:
            continue
        parts = ((r.get("done") or {}).get("route_parts")
                 or (r.get("route_timeout") or {}).get("parts") or {})
        prow.append([f"{a:,.0f}"] + [fmt(parts.get(k)) for k in
                                     ("navigation", "distances", "taut_legs", "best_route",
                                      "leg", "station_leg")])
    text += ["Inside the navigation and route stages (s, instrumented engine calls; a stopped "
             "run shows what had finished):", "",
             table(["area m²", "navigation()", "distances()", "taut_legs()", "best_route()",
                    "leg(), all legs", "station_leg(), all legs"], prow), ""]
    return "\n".join(text), misses


def _key(a: float) -> str:
    return f"{a:g}"


def selection_section(runs: list[dict]) -> str:
    rows = []
    for r in runs:
        if r["selector"] != "exact":
            continue
        d = r.get("done")
        name = "sample (336 m²)" if r["floor"] == "sample" else f"{float(r['floor']):,.0f} m²"
        steps = "; ".join(f"{e['step']} {e['time']:.1f} s" for e in r.get("steps", []))
        if not d:
            sel = r["stages"].get("selection")
            why = r.get("error", "no result")
            cand = next((e["message"] for e in r["events"]
                         if e.get("stage") == "candidates"), "–")
            rows.append([name, cand] + ["–"] * 10
                        + [f"{why}; steps done: {steps or 'none'}"
                           + (f"; selection {sel['duration']:.1f} s" if sel else "")])
            continue
        g = next((x.get("done") for x in runs if x["floor"] == r["floor"]
                  and x["selector"] == "greedy" and x.get("done")), None)
        lp = d.get("lp") or {}
        bounds = [x for x in (d["lower_bound"], lp.get("bound")) if x is not None]
        best = d["n_stations"]
        lb = _ceil(max(bounds)) if bounds else None
        rows.append([
            name, fmt(d["n_candidates"]), fmt(d["n_targets"]), fmt(lp.get("groups")),
            fmt(d["greedy_count"]), fmt(d["backtracked"]),
            fmt(d["exact_count"]) if d["exact_count"] is not None else "none found",
            f"{d['lower_bound']:.2f}" if d["lower_bound"] is not None else "none",
            f"{d['exact_time']:.1f} ({d['exact_status']})",
            f"{lp['bound']:.2f}" if lp.get("bound") is not None else "–",
            f"{lp['time']:.1f}" if lp else "–",
            f"{best} vs ≥ {lb}: {(best - lb) / best:.1%}" if lb is not None else "–",
            f"{g['timings']['selection']:.2f}" if g else "–", steps])
    return "\n".join([
        "Stations for 90 % coverage. Greedy (before and after backtracking) against the "
        "engine's integer programme (HiGHS through scipy.optimize.milp, within the time "
        "limit) and, computed here, the linear relaxation of the same weighted model "
        "(scipy.optimize.linprog, HiGHS): a lower bound that is cheap to get. Gap = (stations "
        "planned − best lower bound, rounded up) / stations planned.", "",
        table(["floor", "candidates", "target cells", "weighted cells", "greedy",
               "+ backtracking", "exact (MILP)", "MILP bound", "MILP s (status)",
               "LP bound", "LP s", "plan vs bound: gap", "greedy selection s",
               "exact selector's steps"], rows), ""])


def _ceil(x: float) -> int:
    import math

    return math.ceil(x - 1e-6)


def _headline(runs: list[dict], misses: list[str]) -> list[str]:
    out = []
    greedy = [r for r in runs if r["selector"] == "greedy" and r["floor"] != "sample"]
    if greedy:
        areas = [float(r["floor"]) for r in greedy]
        names = _stage_names(greedy)
        ks = []
        for st in names:
            k = _exp(areas, [_times(r).get(st) for r in greedy])
            ks.append(f"{st} {k}")
        out.append("growth exponents of time with area (greedy): " + ", ".join(ks))
    biggest = max((float(r["floor"]) for r in greedy), default=0.0)
    if misses:
        out += misses
    elif biggest >= 20000:
        out.append(f"scaling: {biggest:,.0f} m² meets 30 s and 2 GiB")
    else:
        out.append(f"scaling: largest floor run {biggest:,.0f} m² (the 30,000 m² target was "
                   "not run)")
    for r in runs:
        d = r.get("done")
        if r["selector"] != "exact" or not d:
            continue
        lp = (d.get("lp") or {}).get("bound")
        bounds = [x for x in (d["lower_bound"], lp) if x is not None]
        name = "sample" if r["floor"] == "sample" else f"{float(r['floor']):,.0f} m²"
        lb = f", lower bound {_ceil(max(bounds))}" if bounds else ", no bound"
        out.append(f"selection, {name}: greedy {d['backtracked']}, exact "
                   f"{d['exact_count'] if d['exact_count'] is not None else 'none found'} "
                   f"({d['exact_status']}, {d['exact_time']:.0f} s){lb}")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--child", nargs=2, metavar=("FLOOR", "SELECTOR"), help=argparse.SUPPRESS)
    ap.add_argument("--no-route", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--lp", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sizes", type=float, nargs="+", default=[300, 3000, 30000])
    ap.add_argument("--route-budget", type=float, default=150.0,
                    help="stop a route stage after this many seconds")
    ap.add_argument("--time-limit", type=float, default=60.0,
                    help="time limit of the exact selector, s")
    ap.add_argument("--timeout", type=float, default=480.0, help="limit of one run, s")
    ap.add_argument("--no-exact", action="store_true")
    ap.add_argument("--md", help="write the markdown sections here")
    ap.add_argument("--json", help="write the raw results here")
    args = ap.parse_args()
    if args.child:
        args.floor, args.selector = args.child
        child(args)
        return

    runs = []
    for a in args.sizes:
        runs.append(run_one(_key(a), "greedy", route_budget=args.route_budget,
                            time_limit=args.time_limit, timeout=args.timeout, seed=args.seed))
    if not args.no_exact:
        runs.append(run_one("sample", "greedy", timeout=args.timeout))
        runs.append(run_one("sample", "exact", no_route=True, time_limit=args.time_limit,
                            timeout=args.timeout, lp=True))
        for a in args.sizes:  # the LP bound too, where HiGHS can solve it in the limit
            runs.append(run_one(_key(a), "exact", no_route=True, time_limit=args.time_limit,
                                timeout=args.timeout, seed=args.seed, lp=a <= 10000))
    scal, misses = scaling_section(runs, args.sizes)
    out = ["## Scaling with floor area", "",
           f"Synthetic offices (seed {args.seed}), default settings, one fresh process per "
           "run, both cores available to numba.", "", scal]
    if misses:
        out += ["**Misses of the targets** (30,000 m² under 30 s and 2 GiB):", ""]
        out += [f"- {m}" for m in misses] + [""]
    if not args.no_exact:
        out += ["## Selection: greedy vs exact", "", selection_section(runs)]
    text = "\n".join(out)
    print(text)
    if args.md:
        Path(args.md).write_text(text + "\n")
        Path(args.md + ".json").write_text(json.dumps({"headline": _headline(runs, misses)}))
    if args.json:
        Path(args.json).write_text(json.dumps(runs, indent=1, default=str))


if __name__ == "__main__":
    main()
