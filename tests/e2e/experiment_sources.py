#!/usr/bin/python3 -s
"""`steadymap experiment` on a KITTI data set and a PCD data set, end to end.

Usage: experiment_sources.py --steadymap BIN --data TINY_DATA --work DIR

Both are written from the tiny fixture's two simulated traversals of one street (e2e_util.write_layouts):
the day-0 traversal's first 200 scans (10 s, about 30 m) are the mapping sequence, the day-1
traversal's first 100 (5 s: evaluate's convergence window is 3 s) the localisation sequence (it
starts 0.7 m from the day-0 start, inside the map). Their poses are the
simulator's truth, so both sequences share the simulation's world frame, as a data set must.
  kitti_data: sequences/00 ("format": "kitti" given), sequences/01 (detected); poses.txt + calib.txt;
              no odometry: localize derives it from the poses with the run's seed.
  pcd_data:   00/pcd (VIEWPOINT poses), 01/pcd (identity VIEWPOINT, "poses": a TUM file, and
              "odometry": a TUM file of the same poses, z down).
One experiment over both worlds: baseline and static maps x methods baseline and combined, from the
poses' first pose (--init gaussian), 200 particles: 8 runs. Checks:
  - plan.json: no partition-score job; map and run commands carry --format (and --poses, --odometry
    for PCD 01, --odometry-seed for KITTI 01); a run's references are its world's align-gt output;
  - results.csv: the 8 runs, ate_truth = ate_gt (no simulator truth), finite and below ATE_BOUND_M;
  - results.md: the partition scores "not available (no truth)" for both worlds; the figures exist;
  - a second experiment reuses every job; a rewritten poses file re-runs the jobs that read it.
"""
import csv
import json
import math
import os
import sys

from e2e_util import arguments, run, write_layouts

MAP_SCANS, LOC_SCANS = 200, 100
# The bound on each run's ATE RMSE, from the map, not from the runs: a run that tracks stays inside one
# NDT cell (0.6 m, the paper's voxel) of its poses; a lost run, or a map in another frame, is metres
# off. Half a cell. Measured (2026-12-18, this test, 8 runs): 0.022-0.028 m, KITTI (odometry derived
# with 2 % noise) and PCD (the exact odometry of the index) alike, all converged.
ATE_BOUND_M = 0.3


def write_index(path, entries):
    with open(path, "w") as f:
        json.dump({"traversals": entries}, f, indent=2)


def write_data_sets(tiny, work):
    names = json.load(open(os.path.join(tiny, "preset.json")))["traversals"]
    day0, day1 = (os.path.join(tiny, t["name"]) for t in names[:2])
    kitti, pcd = os.path.join(work, "kitti_data"), os.path.join(work, "pcd_data")
    write_layouts(day0, MAP_SCANS, kitti=os.path.join(kitti, "sequences", "00"), pcd=os.path.join(pcd, "00", "pcd"))
    write_layouts(day1, LOC_SCANS, kitti=os.path.join(kitti, "sequences", "01"), pcd=os.path.join(pcd, "01", "pcd"),
                  pcd_poses=os.path.join(pcd, "poses", "01.tum"), pcd_odometry=os.path.join(pcd, "odometry", "01.tum"))
    write_index(os.path.join(kitti, "preset.json"),
                [{"name": "00", "day": 0, "mapping": True, "format": "kitti", "path": "sequences/00"},
                 {"name": "01", "day": 1, "mapping": False, "path": "sequences/01"}])
    write_index(os.path.join(pcd, "preset.json"),
                [{"name": "00", "day": 0, "mapping": True, "format": "pcd"},
                 {"name": "01", "day": 1, "mapping": False, "poses": "poses/01.tum", "odometry": "odometry/01.tum"}])
    return kitti, pcd


def check_plan(out, kitti, pcd):
    jobs = {j["id"]: j for j in json.load(open(os.path.join(out, "plan.json")))}
    assert not [i for i, j in jobs.items() if j["command"][0] == "partition-score"], "no partition-score job without truth"
    for world, seq in (("kitti_data", os.path.join(kitti, "sequences", "00")), ("pcd_data", os.path.join(pcd, "00"))):
        cmd = jobs[f"map_{world}_00_baseline"]["command"]
        fmt = world.split("_")[0]
        assert cmd[:5] == ["build", "--traversal", seq, "--format", fmt], f"{world} map job: {cmd}"
        assert "--world-from" not in cmd, f"{world}: a map in its poses' frame: {cmd}"
    runs = [j for j in jobs.values() if j["kind"] == "run"]
    assert len(runs) == 8, f"expected 8 run jobs, found {len(runs)}"
    for j in runs:
        cmd, gt = j["command"], os.path.join(out, j["world"], "gt", "01.tum")
        assert j["reference"] == gt and j["reference_gt"] == gt, f"{j['id']}: references {j['reference']}, {j['reference_gt']}"
        if j["world"] == "kitti_data":
            assert cmd[5:9] == ["--format", "kitti", "--odometry-seed", str(j["seed"])], f"{j['id']}: {cmd}"
        else:
            assert cmd[5:11] == ["--format", "pcd", "--poses", os.path.join(pcd, "poses", "01.tum"), "--odometry",
                                 os.path.join(pcd, "odometry", "01.tum")], f"{j['id']}: {cmd}"


def check_results(out):
    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8, f"expected 8 runs (2 worlds x 2 map types x 2 methods), found {len(rows)}"
    assert {(r["world"], r["map_type"], r["method"]) for r in rows} == {
        (w, t, m) for w in ("kitti_data", "pcd_data") for t in ("baseline", "static") for m in ("baseline", "combined")}
    for r in rows:
        ate, gt = float(r["ate_truth"]), float(r["ate_gt"])
        print(f"{r['world']} {r['map_type']} map, {r['method']}: ATE RMSE {ate:.4f} m, converged {r['converged']}")
        assert math.isfinite(ate) and ate == gt, f"{r['run']}: ate_truth {ate}, ate_gt {gt} (one reference: the source's poses)"
        assert ate < ATE_BOUND_M, f"{r['run']} ({r['world']}, {r['map_type']} map, {r['method']}): ATE {ate} m >= {ATE_BOUND_M} m"
        assert r["converged"] == "1" and r["loc_traversal"] == "01" and r["days"] == "1", f"{r['run']}: {r}"
    md = open(os.path.join(out, "results.md")).read()
    for world in ("kitti_data", "pcd_data"):
        assert f"| {world} | 01 | not available (no truth) |" in md, f"results.md: partition scores of {world}:\n{md}"
    assert "| 3: static map + combined is best |" in md, "the findings of the paired runs"
    for fig in ("fig3_boxplot.png", "ate_vs_days.png"):
        assert os.path.getsize(os.path.join(out, fig)) > 0, fig


def main():
    a = arguments()
    kitti, pcd = write_data_sets(a.data, a.work)
    config = os.path.join(a.work, "experiment.yaml")
    with open(config, "w") as f:
        f.write("map_types: [baseline, static]\nmethods: [baseline, combined]\nparticles: 200\nseed: 1\nthreads_per_job: 1\n"
                "localize_args: [--init, gaussian]\n")
    out = os.path.join(a.work, "exp")
    experiment = [a.steadymap, "experiment", "--config", config, "--data", kitti, "--data", pcd, "--out", out, "--jobs", "2", "--quiet"]
    first = run(experiment)
    assert "ran 14 " in first, f"2 x (2 maps, 1 ground truth, 4 runs):\n{first}"
    check_plan(out, kitti, pcd)
    check_results(out)
    again = run(experiment)
    assert "reused 14 job(s)" in again and "ran 0 " in again, f"a second experiment reuses every job:\n{again}"
    # PCD 01's poses file rewritten with other bytes (the same poses and a comment): the jobs
    # that read it, its ground truth and its 4 runs, re-run; the rest is reused.
    poses = os.path.join(pcd, "poses", "01.tum")
    text = open(poses).read()
    os.remove(poses)
    open(poses, "w").write("# the same poses, rewritten\n" + text)
    stale = run(experiment)
    assert "reused 9 job(s)" in stale and "ran 5 (5 of them stale" in stale, f"the jobs that read the poses re-run:\n{stale}"
    check_results(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
