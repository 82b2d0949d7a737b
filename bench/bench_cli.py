#!/usr/bin/python3
"""Whole-process speed of `steadymap build` and `steadymap localize`, beside their peers, in one run.

Times the CLI as a user runs it (start-up, map loading, reading, deskew, partition, filter or map,
writing), R times each, and in the same run the peers on the same scans: OctoMap's
`insertPointCloud` (bench_mapping, OctoMap's reading and conversion excluded) for `build`, and PCL's
NDT scan-to-map tracking (bench_localization, its reading excluded) for `localize`. Reports scans
per second, the real-time factor at the scan rate, the peer ratio, CPU time, peak RSS and the xy ATE.

    bench/bench_cli.py --data DATASET [--bin build/bin] [--repeat 3] [--threads 1,2] [--out DIR]

DATASET is a folder written by `steadymap simulate` (preset.json): the map is built from its first
mapping traversal, the first other traversal is localised in that traversal's static map
(`--method combined --particles 500`, uniform start as in the paper, the reference its truth poses),
and again in a static map built from the simulator's exact poses. PCL starts at the known pose,
so compare its xy ATE with the xy ATE after convergence. The targets of the project
(docs/RESULTS.md): build >= 10x real time and >= 10x OctoMap; localize >= 25x real time at an xy
ATE no worse than PCL NDT's; the paper profile (configs/localizer_paper.yaml) <= 4.5 ms per scan on
the first --paper-scans scans.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time


def run(cmd):
    """Runs cmd as a user would; its wall time [s], CPU time [s] and peak RSS [MB] (wait4), stdout."""
    with tempfile.TemporaryFile(mode="w+") as out, tempfile.TemporaryFile(mode="w+") as err:
        t0 = time.monotonic()
        p = subprocess.Popen(cmd, stdout=out, stderr=err)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.monotonic() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        text = out.read()
        if p.returncode != 0:
            sys.exit(f"bench_cli: {' '.join(cmd)} exited with {p.returncode}:\n{text}{err.read()}")
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "rss_mb": usage.ru_maxrss / 1024.0, "out": text}


def traversals(data):
    with open(os.path.join(data, "preset.json")) as f:
        index = json.load(f)
    ts = index["traversals"]
    mapping = next(t for t in ts if t["mapping"])
    other = next(t for t in ts if not t["mapping"])
    return os.path.join(data, mapping["name"]), os.path.join(data, other["name"])


def scans_in(traversal):
    with open(os.path.join(traversal, "velodyne_left.timestamps")) as f:
        return sum(1 for line in f if line.strip())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", required=True, help="a folder written by `steadymap simulate`")
    ap.add_argument("--bin", default="build/bin", help="folder of steadymap, bench_mapping, bench_localization")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each timed command (default 3; best and worst shown)")
    ap.add_argument("--threads", default="1,2", help="build --threads values to time (default 1,2)")
    ap.add_argument("--rate", type=float, default=20.0, help="scan rate [Hz] for the real-time factor (default 20)")
    ap.add_argument("--out", default="", help="keep the maps and estimates here (default: a temporary folder)")
    ap.add_argument("--octomap-scans", type=int, default=600, help="scans OctoMap inserts (default 600: it is slow)")
    ap.add_argument("--octomap-repeat", type=int, default=3, help="OctoMap runs, the median reported (default 3)")
    ap.add_argument("--paper-scans", type=int, default=400, help="scans the paper profile localises (default 400; 0: skip)")
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                    help="the source tree (for configs/localizer_paper.yaml)")
    ap.add_argument("--no-peers", action="store_true", help="skip OctoMap and PCL")
    a = ap.parse_args()
    exe = os.path.join(a.bin, "steadymap")
    out = a.out or tempfile.mkdtemp(prefix="bench_cli_")
    os.makedirs(out, exist_ok=True)
    t_map, t_loc = traversals(a.data)
    n_map, n_loc = scans_in(t_map), scans_in(t_loc)
    truth = os.path.join(t_loc, "truth", "poses_velodyne.tum")
    rows = []

    def row(what, n, runs, peer=None, extra=""):
        walls = sorted(r["wall"] for r in runs)
        best, worst = walls[0], walls[-1]
        cpu = min(r["cpu"] for r in runs)
        rss = max(r["rss_mb"] for r in runs)
        rate = n / best
        text = (f"| {what} | {n} | {1e3 * best / n:.2f}–{1e3 * worst / n:.2f} | {rate:.0f} | {rate / a.rate:.1f}× "
                f"| {1e3 * cpu / n:.2f} | {rss:.0f} | {peer if peer else ''} | {extra} |")
        rows.append(text)

    # ---- build ----------------------------------------------------------------------------------
    build_runs = {}  # --threads → its timed runs
    for threads in [int(t) for t in a.threads.split(",") if t]:
        runs = [run([exe, "build", "--traversal", t_map, "--map-type", "baseline", "--threads", str(threads), "-q",
                     "-o", os.path.join(out, f"baseline_t{threads}.h5")]) for _ in range(a.repeat)]
        build_runs[threads] = runs
    static_map = os.path.join(out, "static.h5")
    run([exe, "build", "--traversal", t_map, "--map-type", "static", "-q", "-o", static_map])
    octomap_rate = None
    if not a.no_peers:
        # The median of several runs, so that one slow or fast run does not decide the ratio.
        rates = []
        for _ in range(max(1, a.octomap_repeat)):
            bm = run([os.path.join(a.bin, "bench_mapping"), "--sim", t_map, "--sim-scans", str(min(n_map, a.octomap_scans)),
                      "--repeat", "1"])
            found = re.findall(r"\|\s*octomap insertPointCloud\s*\|\s*([\d.]+)", bm["out"])
            if found:
                rates.append(float(found[-1]))
        octomap_rate = sorted(rates)[len(rates) // 2] if rates else None
    for threads, runs in build_runs.items():
        best = n_map / min(r["wall"] for r in runs)
        peer = (f"{best / octomap_rate:.1f}× OctoMap (median of {max(1, a.octomap_repeat)}: {octomap_rate:.0f} scans/s)"
                if octomap_rate else "")
        row(f"`build --map-type baseline --threads {threads}`", n_map, runs, peer)

    # ---- localize ----------------------------------------------------------------------------
    # In the static map from the aligned radar ground truth (the paper's map poses: the map limits
    # the accuracy) and in one from the simulator's exact poses (the localisers are the limit).
    truth_map = os.path.join(out, "static_truth.h5")
    run([exe, "build", "--traversal", t_map, "--map-type", "static", "--poses", "truth", "-q", "-o", truth_map])
    for label, map_path in (("radar-GT map", static_map), ("exact-pose map", truth_map)):
        est = os.path.join(out, f"estimate_{os.path.basename(map_path)}.tum")
        runs = [run([exe, "localize", "--map", map_path, "--traversal", t_loc, "--method", "combined", "--particles", "500",
                     "--reference", truth, "-q", "-o", est]) for _ in range(a.repeat)]
        ev = json.loads(run([exe, "evaluate", "--estimate", est, "--reference", truth, "--json"])["out"])
        peer = ""
        if not a.no_peers:
            bl_json = os.path.join(out, f"bench_localization_{os.path.basename(map_path)}.json")
            run([os.path.join(a.bin, "bench_localization"), "--map", map_path, "--traversal", t_loc, "--reference", truth,
                 "--particles", "500", "--json", bl_json])
            with open(bl_json) as f:
                pcl = next((r for r in json.load(f) if r["method"].lower().startswith("pcl")), None)
            if pcl:
                peer = f"PCL NDT {pcl['mean_ms']:.1f} ms per scan (its alignment only), xy ATE {pcl['ate_xy_rmse_m']:.3f} m"
        ate = (f"xy ATE {ev['ate_xy_rmse']:.3f} m; after convergence ({ev['convergence_time']:.1f} s) "
               f"xy {ev['ate_xy_rmse_converged']:.3f} m, 3-D {ev['ate_rmse_converged']:.3f} m")
        row(f"`localize --method combined --particles 500`, {label}", n_loc, runs, peer, ate)

    # ---- the paper profile (configs/localizer_paper.yaml: 2000 particles, every scan cell) ------
    # The same first scans in the radar-GT static map; its peer is PCL NDT's alignment above.
    if a.paper_scans > 0:
        paper = os.path.join(a.source, "configs", "localizer_paper.yaml")
        n_paper = min(n_loc, a.paper_scans)
        est = os.path.join(out, "estimate_paper.tum")
        runs = [run([exe, "localize", "--map", static_map, "--traversal", t_loc, "--config", paper, "--method", "combined",
                     "--max-scans", str(n_paper), "--reference", truth, "-q", "-o", est]) for _ in range(a.repeat)]
        ev = json.loads(run([exe, "evaluate", "--estimate", est, "--reference", truth, "--json"])["out"])
        row("`localize --config configs/localizer_paper.yaml --method combined`, radar-GT map", n_paper, runs,
            "PCL NDT: the row above", f"xy ATE {ev['ate_xy_rmse']:.3f} m (the paper's NDT-MCL, uniform start)")

    print(f"data: {os.path.basename(os.path.normpath(a.data))} (map traversal {os.path.basename(t_map)}, {n_map} scans; "
          f"localised {os.path.basename(t_loc)}, {n_loc} scans); {os.cpu_count()} cores; best of {a.repeat}\n")
    print("| whole process | scans | ms per scan (best–worst) | scans/s | real time | CPU ms per scan | peak RSS MB | peer, same run | accuracy |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
