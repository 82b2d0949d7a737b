"""What the cluster tests (cluster_local.py, cluster_engines.py) run and compare: the tiny experiment
cut short and a two-traversal build plan, on the tiny data set of the e2e fixture."""
import csv
import json
import os

import h5py
import numpy as np

# The tiny matrix of e2e_experiment_tiny (both map types x baseline, combined x the day-1 traversal),
# cut short like e2e_experiment_worlds: maps of 300 scans, runs of 150. Per task 500 MB, 20 min.
EXPERIMENT_YAML = """map_types: [baseline, static]
methods: [baseline, combined]
particles: 500
seed: 1
threads_per_job: 1
build_args: [--max-scans, "300"]
localize_args: [--max-scans, "150"]
cluster:
  max_running: 2
  memory: 500M
  time: "00:20:00"
"""
BUILD_SCANS = "200"  # per traversal of the build plan


def traversals(data):
    """The tiny data set's two traversals (day 0, day 1), as folders."""
    with open(os.path.join(data, "preset.json")) as f:
        names = [t["name"] for t in json.load(f)["traversals"]]
    assert len(names) >= 2, f"{data}/preset.json lists {len(names)} traversals, the cases need two"
    return [os.path.join(data, n) for n in names]


def write_config(folder):
    path = os.path.join(folder, "experiment.yaml")
    with open(path, "w") as f:
        f.write(EXPERIMENT_YAML)
    return path


def experiment_args(steadymap, config, data, out):
    return [steadymap, "experiment", "--config", config, "--data", data, "--out", out]


def build_args(steadymap, trav, out, *extra):
    argv = [steadymap, "build"]
    for t in trav:
        argv += ["--traversal", t]
    return argv + ["--max-scans", BUILD_SCANS, "-o", out, "--quiet", *extra]


def result_rows(out):
    """results.csv rows without the wall time (the one column that differs between runs)."""
    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    assert rows, f"{out}/results.csv has no runs"
    for r in rows:
        r.pop("wall_time")
    return rows


def read_cells(path):
    """{cell key: (n, mean offset, scatter, log-odds, class points)} of an archive (formats/SCHEMA.md)."""
    cells = {}
    with h5py.File(path, "r") as f:
        for g in f["submaps"].values():
            keys, n, mean, scatter, lo, cls = (g[d][...] for d in ("cell_key", "n", "mean_offset", "scatter", "log_odds", "class_points"))
            for i in range(len(n)):
                cells[tuple(int(k) for k in keys[i])] = (int(n[i]), mean[i], scatter[i], float(lo[i]), tuple(int(c) for c in cls[i]))
    return cells


def compare_cells(a, b):
    """How maps a and b (read_cells) differ: counts and the largest float differences of common cells."""
    common = a.keys() & b.keys()
    same_counts = [k for k in common if a[k][0] == b[k][0] and a[k][4] == b[k][4]]
    d = {"cells_a": len(a), "cells_b": len(b), "only_a": len(a.keys() - b.keys()), "only_b": len(b.keys() - a.keys()),
         "common": len(common), "same_n_and_classes": len(same_counts),
         "points_a": sum(c[0] for c in a.values()), "points_b": sum(c[0] for c in b.values())}
    d["mean_max"] = max((float(np.abs(a[k][1] - b[k][1]).max()) for k in same_counts), default=0.0)
    d["scatter_rel_max"] = max((float(np.abs(a[k][2] - b[k][2]).max() / max(1e-9, np.abs(a[k][2]).max())) for k in same_counts), default=0.0)
    d["log_odds_rel_max"] = max((abs(a[k][3] - b[k][3]) / max(1.0, abs(a[k][3])) for k in common), default=0.0)
    d["log_odds_equal"] = sum(1 for k in common if abs(a[k][3] - b[k][3]) <= 1e-5 * max(1.0, abs(a[k][3])))
    return d
