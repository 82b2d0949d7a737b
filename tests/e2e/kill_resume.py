#!/usr/bin/python3 -s
"""SIGKILL during `build` and `experiment` at random points, several times.

Usage: kill_resume.py --steadymap BIN --data TINY_DATA --work DIR [--seed S] [--kills K]

build:      an uninterrupted build is the reference. Then K runs of the same build (the first fresh,
            the others with --resume, so a resumed build is killed too) are SIGKILLed once their
            checkpoint exists, after a further random fraction of the reference's wall time. After each kill the destination must be absent or
            equal, cell by cell, to the reference (`steadymap diff`, exit 0). A last --resume run must
            then write an archive equal to the reference (from the checkpoint, or from the first scan
            when a kill came before the first checkpoint or after the build had finished).
experiment: the same with a 1 x 1 x 2 x 1 matrix, killing the whole process group (the experiment
            and its jobs, as a power cut would). After each kill every file at a destination (maps,
            per-run results, estimates, tables) must be complete: archives open, JSON parses, TUM rows
            have 8 numbers, CSV rows have the header's width. A last run must complete the matrix with
            the reference's results (ATE, RPE, convergence; wall times aside).
The kill points come from random.Random(seed); the wall time of the reference sets their scale.
"""
import argparse
import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, errors="replace", **kw)


def timed_run(argv):
    start = time.monotonic()
    proc = run(argv)
    if proc.returncode != 0:
        sys.exit(f"reference run failed ({proc.returncode}): {' '.join(argv)}\n{proc.stdout}\n{proc.stderr}")
    return time.monotonic() - start


def kill_after(argv, seconds, after_file=None):
    """Starts argv in its own process group and SIGKILLs the group `seconds` after `after_file`
    exists (after the start without one); True if it was killed, False if it finished first."""
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    while after_file and not os.path.exists(after_file) and proc.poll() is None:
        time.sleep(0.01)
    try:
        proc.wait(timeout=seconds)
        return False
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        return True


def is_temporary(name):
    return ".tmp-" in name or name.endswith(".log") or ".partial" in name or ".checkpoint" in name


def check_build(opts, rng, work, traversal):
    ref = os.path.join(work, "reference.h5")
    out = os.path.join(work, "killed.h5")
    base = [opts.steadymap, "build", "--traversal", traversal, "--map-type", "baseline", "--quiet",
            "--checkpoint-every", "40"]
    seconds = timed_run(base + ["-o", ref])
    problems = []
    checkpoint_state = out + ".checkpoint/state.bin"
    for k in range(opts.kills):
        delay = rng.uniform(0.02, 0.18) * seconds  # four kills stay within one build time
        killed = kill_after(base + (["--resume"] if k > 0 else []) + ["-o", out], delay, after_file=checkpoint_state)
        state = "absent"
        if os.path.exists(out):
            same = run([opts.steadymap, "diff", ref, out]).returncode
            state = "equal to the reference" if same == 0 else f"DIFFERENT (diff exit {same})"
            if same != 0:
                problems.append(f"build kill {k}: the destination holds an archive that differs from the reference")
        print(f"  build kill {k}: {delay:.2f} s after its checkpoint ({'killed' if killed else 'finished first'}), "
              f"destination {state}")
        if not killed:
            problems.append(f"build kill {k}: the build finished before the kill; the test did not test a resume")
            return problems
    proc = run(base + ["--resume", "-o", out])
    if proc.returncode != 0:
        problems.append(f"build: the resumed run failed ({proc.returncode}): {proc.stderr.strip()}")
        return problems
    timing = [line for line in proc.stdout.splitlines() if line.startswith("time ")]
    same = run([opts.steadymap, "diff", ref, out])
    print(f"  build resumed: {timing[0] if timing else '?'}; diff exit {same.returncode}")
    if not timing or "(resumed)" not in timing[0]:
        problems.append("build: the last run did not continue from the checkpoint")
    if same.returncode != 0:
        problems.append(f"build: the resumed archive differs from the uninterrupted one:\n{same.stdout}")
    left = [n for n in os.listdir(work) if ".tmp-" in n or n.endswith(".checkpoint") and n.startswith("killed")]
    if left:
        problems.append(f"build: left behind after the resumed build: {left}")
    return problems


def invalid_files(opts, folder):
    """Files at a destination (not temporaries or logs) that are not complete."""
    bad = []
    for root, dirs, names in os.walk(folder):
        dirs[:] = [d for d in dirs if not is_temporary(d)]
        for name in names:
            path = os.path.join(root, name)
            if is_temporary(name):
                continue
            try:
                if name.endswith(".h5"):
                    if run([opts.steadymap, "inspect", path]).returncode != 0:
                        bad.append(f"{path}: does not open as an archive")
                elif name.endswith(".json"):
                    with open(path) as f:
                        json.load(f)
                elif name.endswith(".tum"):
                    with open(path) as f:
                        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
                    if not rows or any(len(r) != 8 or not all(float(v) == float(v) for v in r) for r in rows):
                        bad.append(f"{path}: not a complete TUM file")
                elif name.endswith(".csv"):
                    with open(path) as f:
                        rows = list(csv.reader(f))
                    if not rows or any(len(r) != len(rows[0]) for r in rows):
                        bad.append(f"{path}: rows of different widths")
            except (ValueError, OSError) as e:
                bad.append(f"{path}: {e}")
    return bad


def results(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    keep = ("map_type", "method", "loc_traversal", "ate_truth", "ate_gt", "rpe", "converged", "convergence_s")
    return sorted(tuple(r[k] for k in keep) for r in rows)


def check_experiment(opts, rng, work):
    config = os.path.join(work, "experiment.yaml")
    with open(config, "w") as f:
        f.write("map_types: [static]\nmethods: [baseline, combined]\nparticles: 200\nseed: 1\nthreads_per_job: 1\n")
    base = [opts.steadymap, "experiment", "--config", config, "--data", opts.data, "--jobs", "2"]
    ref = os.path.join(work, "exp_reference")
    out = os.path.join(work, "exp_killed")
    seconds = timed_run(base + ["--out", ref])
    problems = []
    for k in range(opts.kills):
        delay = rng.uniform(0.05, 0.95) * seconds
        killed = kill_after(base + ["--out", out], delay)
        bad = invalid_files(opts, out)
        print(f"  experiment kill {k}: after {delay:.2f} s ({'killed' if killed else 'finished first'}), "
              f"{len(bad)} incomplete files at destinations")
        problems += [f"experiment kill {k}: {b}" for b in bad]
        if not killed:
            break
    proc = run(base + ["--out", out])
    if proc.returncode != 0:
        problems.append(f"experiment: the resumed run failed ({proc.returncode}): {proc.stderr.strip()}")
        return problems
    problems += [f"experiment after resume: {b}" for b in invalid_files(opts, out)]
    want, got = results(os.path.join(ref, "results.csv")), results(os.path.join(out, "results.csv"))
    print(f"  experiment resumed: {len(got)} runs, {'same results as' if want == got else 'DIFFERENT from'} the reference")
    if want != got:
        problems.append(f"experiment: results after kills and resume differ:\n  reference {want}\n  resumed   {got}")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steadymap", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--kills", type=int, default=4)
    opts = ap.parse_args()
    shutil.rmtree(opts.work, ignore_errors=True)
    os.makedirs(opts.work)
    rng = random.Random(opts.seed)
    traversal = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data)
                       if os.path.isdir(os.path.join(opts.data, d)))[0]
    problems = check_build(opts, rng, opts.work, traversal) + check_experiment(opts, rng, opts.work)
    assert not problems, "FAILED:\n" + "\n".join(problems)
    return 0


if __name__ == "__main__":
    sys.exit(main())
