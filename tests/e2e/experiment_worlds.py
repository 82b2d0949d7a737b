#!/usr/bin/python3 -s
"""The experiment on two worlds x two localiser profiles, end to end, kept cheap.

Usage: experiment_worlds.py --steadymap BIN --data TINY_DATA --source SOURCE_DIR --work DIR

Worlds: the tiny preset simulated with seed 1 (TINY_DATA, the e2e fixture) and with seed 2 (written
here). Profiles: `paper` (configs/localizer_paper.yaml, every steadymap addition off) and
`steadymap` (the defaults). Matrix per world: static map (its first 200 scans) x methods baseline,
combined x the day-1 traversal (its first 120 scans, 12 s, from the uniform +-20 m x [0, 2pi) start):
8 runs. Checks:
  - results.csv has the report's columns, in order, and one row per run;
  - ate_truth and ate_gt of every row are what `steadymap evaluate` recomputes from its `estimate`
    against the traversal's truth and the aligned radar ground truth (to the 4 decimals written);
  - one paired difference of results.md (finding 2, static map + combined - static map + baseline,
    profile steadymap, reference truth) is the mean of the per-world differences of results.csv,
    with the same signs;
  - what the profiles do on these 12 s: every `steadymap` run converges (its search particles, coarse
    level and re-seeding); no `paper` run does (its 2000 particles spread over 40 m x 40 m x 2pi
    converge later than 12 s, if at all): converged 0, ATE above the 1 m convergence threshold.
    Measured (2026-12-17, 2000 particles): paper 1.97-2.19 m, steadymap 0.60-2.32 m with convergence
    after 0.55-1.40 s (with 500 paper particles: 5.1-5.7 m).
"""
import csv
import json
import os
import re
import sys

from e2e_util import arguments, check, run

COLUMNS = ["world", "localizer", "map_traversal", "map_type", "method", "loc_traversal", "days", "seed", "ate_truth",
           "ate_gt", "rpe", "converged", "convergence_s", "estimate", "run", "ate_max", "wall_time"]


def main():
    a = arguments("--source")
    world2 = os.path.join(a.work, "tiny_seed2")
    run([a.steadymap, "simulate", "--preset", "tiny", "--seed", "2", "--no-raw-png", "--out", world2, "--quiet"])
    config = os.path.join(a.work, "experiment.yaml")
    with open(config, "w") as f:
        f.write("map_types: [static]\nmethods: [baseline, combined]\n"
                f"localizers:\n  paper: {os.path.join(a.source, 'configs', 'localizer_paper.yaml')}\n  steadymap: default\n"
                "particles: 500\nseed: 1\nthreads_per_job: 1\n"
                "build_args: [--max-scans, \"200\"]\nlocalize_args: [--max-scans, \"120\"]\n")
    out = os.path.join(a.work, "exp")
    run([a.steadymap, "experiment", "--config", config, "--data", a.data, "--data", world2, "--out", out, "--jobs", "2"])
    worlds = {os.path.basename(os.path.normpath(a.data)): a.data, "tiny_seed2": world2}

    with open(os.path.join(out, "results.csv")) as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS, f"results.csv columns {reader.fieldnames}, expected {COLUMNS}"
        rows = list(reader)
    assert len(rows) == 8, f"expected 8 runs (2 worlds x 2 profiles x 2 methods), found {len(rows)}"
    assert {r["world"] for r in rows} == set(worlds), f"worlds {sorted({r['world'] for r in rows})}"
    assert {r["localizer"] for r in rows} == {"paper", "steadymap"}, "profiles"

    for r in rows:
        estimate = os.path.join(out, r["estimate"])
        truth = os.path.join(worlds[r["world"]], r["loc_traversal"], "truth", "poses_velodyne.tum")
        gt = os.path.join(out, r["world"], "gt", r["loc_traversal"] + ".tum")
        for column, reference in (("ate_truth", truth), ("ate_gt", gt)):
            e = json.loads(run([a.steadymap, "evaluate", "--estimate", estimate, "--reference", reference, "--json"]))
            check(abs(e["ate_rmse"] - float(r[column])) <= 6e-5,
                  f"{r['run']}: {column} {r[column]}, evaluate of {r['estimate']} gives {e['ate_rmse']:.6f}")
        if r["localizer"] == "steadymap":
            assert r["converged"] == "1", f"{r['run']} (steadymap, {r['world']}, {r['method']}) did not converge"
        else:
            check(r["converged"] == "0" and float(r["ate_truth"]) > 1.0,
                  f"{r['run']} (paper, {r['world']}, {r['method']}): converged {r['converged']}, ATE {r['ate_truth']} m; "
                  "expected no convergence within 12 s (update the test and docs/RESULTS.md if this improved)")

    # Finding 2 of profile steadymap against the truth: combined - baseline on the static map, per world.
    ate = {(r["world"], r["localizer"], r["method"]): float(r["ate_truth"]) for r in rows}
    d = [ate[(w, "steadymap", "combined")] - ate[(w, "steadymap", "baseline")] for w in worlds]
    with open(os.path.join(out, "results.md")) as f:
        md = f.read()
    section = md.split("### Profile `steadymap`, reference: truth", 1)[1].split("###", 1)[0]
    m = re.search(r"\| 2: filtering helps \| static map \+ combined − static map \+ baseline \| (\d+) \| (-?[0-9.]+) \| "
                  r"\[(-?[0-9.]+), (-?[0-9.]+)\] \| (\d+) / (\d+) \|", section)
    assert m is not None, "results.md: no finding-2 row for profile steadymap, reference truth:\n" + section
    pairs, mean, better, worse = int(m.group(1)), float(m.group(2)), int(m.group(5)), int(m.group(6))
    assert pairs == 2, f"finding 2: {pairs} pairs, expected 2 (one per world)"
    assert abs(mean - sum(d) / len(d)) <= 2e-4, f"finding 2: mean {mean}, results.csv gives {sum(d) / len(d):.5f}"
    assert (better, worse) == (sum(x < 0 for x in d), sum(x > 0 for x in d)), f"finding 2: signs {better}/{worse}, differences {d}"
    print(f"8 runs checked; finding 2 (steadymap, truth): differences {['%.4f' % x for x in d]}, mean {mean}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
