#!/usr/bin/python3 -s
"""A map's recorded command line holds every option given to `build`, and a plan forwards them.

Usage: provenance.py --steadymap BIN --data TINY_DATA --work DIR

Cases: `build` with --extrinsics, --max-scans, --threads, --labels, --config, --map-type,
--checkpoint-every and --world-from: /provenance@command_line (read with h5py) holds each option
with its value; `build --plan-only` with the same options: every per-traversal job of plan.json holds the options
the builds get (--threads the plan sets itself).
"""
import json
import os
import shlex
import subprocess
import sys

import h5py

from e2e_util import arguments


def main():
    opts = arguments()
    t1, t2 = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data) if d.endswith("-radar-oxford-10k"))[:2]
    config = os.path.join(opts.work, "build config.yaml")  # a space: the line must quote it
    with open(config, "w") as f:
        f.write("map:\n  voxel_size: 0.8\n")
    given = [("--extrinsics", os.path.join(t1, "extrinsics")), ("--max-scans", "12"), ("--threads", "2"),
             ("--labels", "auto"), ("--config", config), ("--map-type", "static"), ("--checkpoint-every", "5"),
             ("--world-from", t1)]
    out = os.path.join(opts.work, "map.h5")
    argv = [opts.steadymap, "build", "--traversal", t2, "--quiet", "-o", out]
    for k, v in given:
        argv += [k, v]
    r = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    problems = []
    checked = 0
    assert r.returncode == 0, f"build: exit {r.returncode}: {r.stderr[-600:]}"
    with h5py.File(out, "r") as f:
        line = f["provenance"].attrs["command_line"]
        line = line.decode() if isinstance(line, bytes) else str(line)
    words = shlex.split(line)
    print("  provenance: " + line)
    for k, v in given + [("--traversal", t2), ("--output", out)]:
        checked += 1
        pairs = list(zip(words, words[1:]))
        if (k, v) not in pairs:
            problems.append(f"the provenance lacks {k} {v}: {line}")

    plan_dir = os.path.join(opts.work, "plan")
    argv = [opts.steadymap, "build", "--traversal", t1, "--traversal", t2, "--plan-only", "--plan-dir", plan_dir,
            "-o", os.path.join(opts.work, "merged.h5")]
    for k, v in given:
        argv += [k, v]
    r = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    checked += 1
    if r.returncode != 0:
        problems.append(f"build --plan-only: exit {r.returncode}: {r.stderr.strip()[-400:]}")
    else:
        with open(os.path.join(plan_dir, "plan.json")) as f:
            builds = [j for j in json.load(f) if j["id"].startswith("map_")]
        checked += 1
        if len(builds) != 2:
            problems.append(f"plan.json: expected 2 build jobs, found {len(builds)}")
        forwarded = [x for x in given if x[0] != "--threads"]  # the plan sets --threads per job itself
        for j in builds:
            job = j["command"]
            for k, v in forwarded:
                checked += 1
                if (k, v) not in list(zip(job, job[1:])):
                    problems.append(f"job {j['id']} lacks {k} {v}: {job}")
    for p in problems:
        print("FAIL " + p)
    print(f"{checked - len(problems)} passed, {len(problems)} failed")
    assert checked > 0, "no case was checked"
    assert not problems, f"{len(problems)} case(s) failed:\n" + "\n".join(problems)
    return 0


if __name__ == "__main__":
    sys.exit(main())
