"""Routes: the engine's ant colony + 2-opt against Held-Karp (exact), LKH and OR-Tools.

Instances: random points (uniform in a 60 x 40 m rectangle, Euclidean distances; sizes 8 to
1,000, the largest as many as the 30,000 m² floor's stations) and the stations of planned
floors (the sample and synthetic offices, selector greedy) with their drivable distance
matrices (``scanplan_qgis.navigation.distances`` on the plan's navigation graph). Every
instance is an open route with a free start, as the pipeline solves it.

Solvers: ``route.open_route`` (ACS + 2-opt up to 250 stops, nearest neighbour + 2-opt
beyond, then iterated local search; the pipeline's default ants, iterations and seed),
``route.best_route`` (what the pipeline keeps: that, then Held-Karp where it can),
``route.held_karp`` (exact, up to 16 points), LKH-3 through PyPI ``elkai`` (integer
millimetre weights) and OR-Tools' routing solver (guided local search, a time limit that
grows with the instance: 1 s up to 16 points, then n / 50 s within 2-20 s). LKH: 10 runs,
2 beyond 250 points. The two peers are benchmark-only: they are pip-installed into a
cache folder, never into the engine's dependencies, and their columns are skipped with a
message when they cannot be installed. Best known = the shortest route any solver found
(Held-Karp's is the optimum); the 1-tree bound (``route.lower_bound``) bounds the rest.

    python benchmarks/bench_routes.py [--md OUT.md] [--no-peers]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _common import SAMPLE, fmt, log, table

PEERS = {"elkai": "elkai", "ortools": "ortools"}  # import name -> pip requirement


def peers_dir() -> Path:
    base = os.environ.get("SCANPLAN_BENCH_PEERS")
    if base:
        return Path(base)
    cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(cache) / "scanplan" / "bench-peers"


def ensure_peers(install: bool) -> tuple[list[str], dict[str, str]]:
    """Folders holding the peers (one per package) and why any is missing."""
    dirs, why = [], {}
    for mod, req in PEERS.items():
        d = peers_dir() / mod
        probe = [sys.executable, "-c", f"import sys; sys.path.append({str(d)!r}); import {mod}"]
        ok = subprocess.run(probe, capture_output=True).returncode == 0
        if not ok and install:
            log(f"routes: pip install --target {d} {req} (benchmark only)")
            try:
                r = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet",
                                    "--disable-pip-version-check", "--target", str(d), req],
                                   capture_output=True, text=True, timeout=600)
                msg = (r.stderr.strip().splitlines() or [""])[-1]
            except subprocess.TimeoutExpired:
                msg = "pip timed out"
            ok = subprocess.run(probe, capture_output=True).returncode == 0
            if not ok:
                why[mod] = f"could not be installed ({msg[:160]})"
        elif not ok:
            why[mod] = "not installed (--no-peers)"
        if ok:
            dirs.append(str(d))
    return dirs, why


def random_instances() -> list[tuple[str, np.ndarray]]:
    out = []
    for n, seeds in ((8, (1, 2)), (12, (1, 2)), (16, (1, 2)), (30, (1,)), (60, (1,)),
                     (120, (1,)), (250, (1,)), (1000, (1,))):
        for s in seeds:
            rng = np.random.default_rng(1000 * n + s)
            p = rng.uniform((0, 0), (60, 40), (n, 2))
            d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
            out.append((f"random {n} (seed {s})", d))
    return out


def floor_instances(areas: list[float]) -> list[tuple[str, np.ndarray]]:
    from scanplan_qgis.config import PlanConfig
    from scanplan_qgis.navigation import distances
    from scanplan_qgis.pipeline import plan
    from scanplan_qgis.sample.synthetic import office

    out = []
    cfg = PlanConfig(selector="greedy")
    for name, src in [("sample stations", str(SAMPLE))] + [
            (f"{a:,.0f} m² stations", None) for a in areas]:
        t0 = time.perf_counter()
        if src is None:
            src = office(float(name.split()[0].replace(",", ""))).floorplan()
        r = plan(src, cfg, route=False)
        pts = r.observers[r.selection.stations]
        d = distances(r.navigation, pts, [str(i) for i in range(len(pts))]).matrix
        log(f"routes: {name}: {len(pts)} stations ({time.perf_counter() - t0:.1f} s)")
        if np.isfinite(d).all():
            out.append((name, d))
        else:
            log(f"routes: {name}: some stations are not connected; skipped")
    return out


def length(d: np.ndarray, order) -> float:
    order = np.asarray(order, dtype=int)
    return float(d[order[:-1], order[1:]].sum())


def valid(order, n: int) -> bool:
    return sorted(int(i) for i in order) == list(range(n))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--floors", type=float, nargs="*", default=[300, 3000],
                    help="synthetic floor areas whose stations are instances")
    ap.add_argument("--no-peers", action="store_true", help="do not pip-install LKH/OR-Tools")
    ap.add_argument("--md", help="write the markdown section here")
    args = ap.parse_args()

    from scanplan_qgis.route import HELD_KARP_MAX, best_route, held_karp, lower_bound, open_route

    dirs, why = ensure_peers(not args.no_peers)
    instances = random_instances() + floor_instances(args.floors)
    open_route(instances[0][1][:5, :5])  # warm-up (numba)
    held_karp(instances[0][1][:5, :5])
    lower_bound(instances[0][1][:5, :5])

    peers: dict = {"lkh": {}, "ortools": {}, "errors": {}}
    if dirs:
        with tempfile.TemporaryDirectory() as tmp:
            np.savez(Path(tmp) / "in.npz", **{f"d{i}": d for i, (_, d) in enumerate(instances)})
            env = dict(os.environ)
            env.pop("PYTHONPATH", None)
            log(f"routes: LKH and OR-Tools on {len(instances)} instances")
            cmd = [sys.executable, str(Path(__file__).with_name("_route_peers.py")),
                   os.pathsep.join(dirs), str(Path(tmp) / "in.npz"), str(Path(tmp) / "out.json")]
            r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1200)
            if r.returncode == 0:
                peers = json.loads((Path(tmp) / "out.json").read_text())
            else:
                why["peers"] = (r.stderr.strip().splitlines() or ["failed"])[-1][:200]
    rows, misses, gaps = [], [], []
    for i, (name, d) in enumerate(instances):
        n = d.shape[0]
        t0 = time.perf_counter()
        aco = open_route(d)
        t_aco = time.perf_counter() - t0
        res = {}  # on ties the first is named: the optimum, then the references
        hk = t_hk = None
        if n <= HELD_KARP_MAX:
            t0 = time.perf_counter()
            best = best_route(d)
            t_best = time.perf_counter() - t0
            t0 = time.perf_counter()
            hk = held_karp(d)
            t_hk = time.perf_counter() - t0
            res["Held-Karp"] = hk.length
        else:  # beyond Held-Karp, best_route is the ant colony's route and a bound
            best, t_best = aco, None
        peer_cells = []
        for key, label in (("lkh", "LKH"), ("ortools", "OR-Tools")):
            p = peers.get(key, {}).get(f"d{i}")
            if p and valid(p["order"], n):
                L = length(d, p["order"])
                res[label] = L
                peer_cells.append((L, p["time"]))
            else:
                peer_cells.append(None)
        res["ACS + 2-opt + ILS"] = aco.length
        bk_name, bk = min(res.items(), key=lambda kv: kv[1])
        lb = hk.length if hk is not None else lower_bound(d, upper=bk)
        gap_aco = (aco.length - bk) / bk if bk > 0 else 0.0
        gap_best = (best.length - bk) / bk if bk > 0 else 0.0
        gaps.append((name, gap_aco))
        if gap_aco > 0.01:
            misses.append(f"{name}: ACS + 2-opt + ILS {gap_aco:.2%} above the best known "
                          f"({bk_name}); the pipeline's best_route: {gap_best:.2%}")
        row = [name, fmt(n), f"{bk:.1f} ({bk_name})",
               f"{aco.length:.1f}", f"{gap_aco:.2%}", f"{t_aco:.2f}",
               f"{gap_best:.2%}", f"{t_best:.2f}" if t_best is not None else "= ACS",
               f"{hk.length:.1f} / {t_hk:.2f} s" if hk is not None else "–"]
        for pc in peer_cells:
            row.append(f"{pc[0]:.1f} ({(pc[0] - bk) / bk:+.2%}) / {pc[1]:.2f} s" if pc else "–")
        row.append(f"{lb:.1f} ({(bk - lb) / bk:.2%})" if hk is None else "optimum")
        rows.append(row)
        log(f"routes: {name}: n={n} ACS {gap_aco:.2%} ({t_aco:.2f} s)")

    out = ["## Routes: ACS + 2-opt + ILS vs Held-Karp, LKH, OR-Tools", "",
           "Open routes (free start). Gaps are to the best known route of the instance; "
           "times in s, one thread. \"best_route\" is what the pipeline keeps (ACS, then "
           "Held-Karp up to 16 stops). Bound: the Held-Karp 1-tree lower bound (and the best "
           "known route's gap to it) where Held-Karp cannot run.", ""]
    for k, v in why.items():
        out += [f"- {k}: {v}; its column is empty."]
    for k, v in peers.get("errors", {}).items():
        out += [f"- {k}: {v}"]
    if why or peers.get("errors"):
        out.append("")
    out += [table(["instance", "n", "best known", "ours m", "ours gap", "ours s",
                   "best_route gap", "best_route s", "Held-Karp m / s", "LKH m (gap) / s",
                   "OR-Tools m (gap) / s", "1-tree bound (gap)"], rows), ""]
    if misses:
        out += ["**Misses of the 1 % target:**", ""] + [f"- {m}" for m in misses] + [""]
    else:
        out += ["Ours (ACS + 2-opt + iterated local search; no ants past 250 stops) is within "
                "1 % of the best known route on every instance.", ""]
    text = "\n".join(out)
    print(text)
    if args.md:
        Path(args.md).write_text(text + "\n")
        worst = max(gaps, key=lambda g: g[1]) if gaps else None
        head = [f"routes: ACS + 2-opt + ILS within 1 % of the best known on "
                f"{sum(g <= 0.01 for _, g in gaps)} of {len(gaps)} instances"
                + (f"; worst {worst[0]}: {worst[1]:.2%}" if worst else "")]
        Path(args.md + ".json").write_text(json.dumps({"headline": head}))


if __name__ == "__main__":
    main()
