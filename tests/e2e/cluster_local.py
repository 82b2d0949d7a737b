#!/usr/bin/python3 -s
"""The reference of the cluster tests, run here with --jobs 2, and the merge against one build.

Usage: cluster_local.py --steadymap BIN --data TINY_DATA --work DIR

Writes into DIR what cluster_engines.py compares with (cluster_case.py): the tiny experiment cut short
(exp/results.csv) and the two-traversal build plan run here (city.h5 = build T0 + build T1 + merge).
Checks the merge against `build --traversal T0 --traversal T1`, one build (docs/CONVENTIONS.md §3):
  - with free space carving nothing (occupancy.miss_log_odds_empty 0, free_lik_min 1: every update a
    hit) the two maps are the same cell by cell: the same cells, N and points per class, means within
    1e-6 m, scatter within 1e-5 and log-odds within 1e-5 relative (float rounding of the sums);
  - with the default carving they differ where one traversal's rays cross the other's cells; the
    numbers are printed (docs/RESULTS.md §10), and the known facts asserted: the merge does not depend
    on the input order (merge T1 T0 is bit-identical to merge T0 T1), one build does (T1 then T0
    differs from T0 then T1).
"""
import json
import os
import subprocess

from cluster_case import build_args, compare_cells, experiment_args, read_cells, traversals, write_config
from e2e_util import arguments, check, run

HITS_ONLY = "occupancy:\n  miss_log_odds_empty: 0\n  free_lik_min: 1\n"


def diff_status(steadymap, a, b):
    """`steadymap diff`: 0 identical, 1 different."""
    return subprocess.run([steadymap, "diff", a, b], capture_output=True).returncode


def main():
    a = arguments()
    exe, w = a.steadymap, a.work
    trav = traversals(a.data)
    run(experiment_args(exe, write_config(w), a.data, os.path.join(w, "exp")) + ["--jobs", "2", "--quiet"])
    run(build_args(exe, trav, os.path.join(w, "city.h5"), "--jobs", "2"))

    hits = os.path.join(w, "hits_only.yaml")
    with open(hits, "w") as f:
        f.write(HITS_ONLY)
    run(build_args(exe, trav, os.path.join(w, "joint_hits.h5"), "--config", hits))
    run(build_args(exe, trav, os.path.join(w, "merged_hits.h5"), "--config", hits, "--jobs", "2"))
    d = compare_cells(read_cells(os.path.join(w, "joint_hits.h5")), read_cells(os.path.join(w, "merged_hits.h5")))
    print("hits only, one build vs merge:", json.dumps(d))
    check(d["only_a"] == 0 and d["only_b"] == 0 and d["same_n_and_classes"] == d["common"] > 1000,
          f"hits only: the merge must have the cells, N and class counts of one build: {d}")
    check(d["mean_max"] <= 1e-6 and d["scatter_rel_max"] <= 1e-5 and d["log_odds_rel_max"] <= 1e-5,
          f"hits only: means, scatter and log-odds must agree to float rounding: {d}")

    run(build_args(exe, trav, os.path.join(w, "joint.h5")))
    run(build_args(exe, trav[::-1], os.path.join(w, "joint_reversed.h5"), "--world-from", trav[0]))
    maps = sorted(os.listdir(os.path.join(w, "city.h5.plan", "maps")))
    parts = [os.path.join(w, "city.h5.plan", "maps", m) for m in maps if m.endswith(".h5")]
    run([exe, "merge", parts[1], parts[0], "-o", os.path.join(w, "city_reversed.h5")])
    check(diff_status(exe, os.path.join(w, "city.h5"), os.path.join(w, "city_reversed.h5")) == 0,
          "merge T1 T0 must be bit-identical to merge T0 T1")
    check(diff_status(exe, os.path.join(w, "joint.h5"), os.path.join(w, "joint_reversed.h5")) == 1,
          "one build of T1 then T0 was expected to differ from T0 then T1 (the later traversal carves the earlier one's cells)")
    joint = read_cells(os.path.join(w, "joint.h5"))
    print("default, one build vs merge:", json.dumps(compare_cells(joint, read_cells(os.path.join(w, "city.h5")))))
    print("default, one build vs one build in the other order:", json.dumps(compare_cells(joint, read_cells(os.path.join(w, "joint_reversed.h5")))))


if __name__ == "__main__":
    main()
