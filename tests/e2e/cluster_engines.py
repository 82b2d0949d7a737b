#!/usr/bin/python3 -s
"""The experiment and a city-scale build through the scripts of --emit, on the real engines.

Usage: cluster_engines.py --engine slurm|parallel --steadymap BIN --data TINY_DATA --work DIR --reference DIR

slurm:    a one-node Slurm cluster on this machine (single_node_slurm.py: munge key, slurm.conf,
          munged + slurmctld + slurmd started and stopped here), the scripts submitted with submit.sh.
parallel: GNU parallel, the scripts run with run.sh.
What runs (cluster_case.py): the tiny experiment cut short, and the two-traversal build plan (one
build per traversal, then the merge). Checks:
  - results.csv has the rows of the reference's `--jobs 2` run (cluster_local.py), wall times aside;
  - the merged map is the reference's, bit for bit (`steadymap diff` exit 0);
  - a plan whose build fails (a traversal folder without data) stops at its stage: no merge runs
    (Slurm: the merge array is cancelled; parallel: run.sh exits non-zero) and no output appears;
  - resume: the scripts started again run no job (each task reports its job reused; no result file
    is rewritten).
Skips (exit 77, ctest SKIP_RETURN_CODE) only when the engine's packages are not installed
(scripts/install_deps.sh installs them).
"""
import glob
import os
import subprocess
import sys

from cluster_case import build_args, experiment_args, result_rows, traversals, write_config
from e2e_util import arguments, run

SKIP = 77


def missing_engine(engine):
    if engine == "slurm":
        from single_node_slurm import missing_programs
        missing = missing_programs()
        return f"not installed: {', '.join(missing)} (Debian: slurm-wlm munge)" if missing else ""
    try:
        version = subprocess.run(["parallel", "--version"], capture_output=True, text=True).stdout
    except FileNotFoundError:
        return "GNU parallel is not installed (Debian: parallel)"
    return "" if "GNU parallel" in version else "`parallel` is not GNU parallel (Debian: parallel, not moreutils)"


def emit(argv, engine, scripts):
    """Runs a steadymap command with --emit ENGINE DIR; the script it names."""
    out = run(argv + ["--emit", engine, scripts])
    return out.strip().splitlines()[-1].strip()


def result_stamps(out):
    """Modification times of every run result and map of an experiment folder."""
    files = glob.glob(os.path.join(out, "runs", "*", "result.json")) + glob.glob(os.path.join(out, "*", "maps", "*.h5"))
    return {f: os.stat(f).st_mtime_ns for f in files}


def submit(slurm, script):
    """Runs submit.sh; the job ids of its stages (the last is the last stage's). Its arguments go to
    every sbatch call: they override the scripts' resources for this small node (a build plan asks
    for 4G a task by default; a one-core machine cannot give a build its two)."""
    small = ["--mem=500M"] + (["--cpus-per-task=1"] if os.cpu_count() < 2 else [])
    proc = subprocess.run([script] + small, capture_output=True, text=True, env=slurm.env)
    assert proc.returncode == 0, f"{script} failed:\n{proc.stdout}\n{proc.stderr}"
    line = proc.stdout.strip().splitlines()[-1]  # steadymap: submitted prepare 1, runs 2, report 3
    return [word.strip(",").split(":")[-1] for word in line.split()[3::2]]


def run_slurm(a, jobs):
    from single_node_slurm import SingleNodeSlurm
    with SingleNodeSlurm(os.path.join(a.work, "slurm")) as slurm:
        ids = {name: submit(slurm, script) for name, script in jobs.items()}
        slurm.wait_idle(timeout=240)
        for name in ("experiment", "build"):
            states = [slurm.job_states(i) for i in ids[name]]
            assert all(s and set(s) == {"COMPLETED"} for s in states), f"{name}: stage states {states}:\n{slurm.logs()}"
        builds, merge = (slurm.job_states(i) for i in ids["failing"])
        assert sorted(builds) == ["COMPLETED", "FAILED"] and merge == ["CANCELLED"], f"a failed build must fail its task and cancel the merge (afterok): builds {builds}, merge {merge}"
        stamps = result_stamps("exp")
        for name in ("experiment", "build"):
            submit(slurm, jobs[name])
        slurm.wait_idle(timeout=120)
        return stamps


def run_parallel(a, jobs):
    for name in ("experiment", "build"):
        run([jobs[name]])
    proc = subprocess.run([jobs["failing"]], capture_output=True, text=True)
    assert proc.returncode != 0, "run.sh of a plan whose build fails must exit non-zero"
    stamps = result_stamps("exp")
    for name in ("experiment", "build"):
        run([jobs[name]])
    return stamps


def main():
    a = arguments("--engine", "--reference")
    why = missing_engine(a.engine)
    if why:
        print(f"SKIP: {a.engine}: {why}")
        sys.exit(SKIP)
    os.chdir(a.work)  # the tasks run where the plans were made
    exe, trav = a.steadymap, traversals(a.data)
    empty = os.path.join(a.work, "no_data_traversal")
    os.makedirs(empty)
    jobs = {
        "experiment": emit(experiment_args(exe, write_config(a.work), a.data, "exp"), a.engine, "scripts_exp"),
        "build": emit(build_args(exe, trav, "city.h5"), a.engine, "scripts_build"),
        "failing": emit(build_args(exe, [trav[0], empty], "failing.h5"), a.engine, "scripts_failing"),
    }
    stamps = run_slurm(a, jobs) if a.engine == "slurm" else run_parallel(a, jobs)

    rows, reference = result_rows("exp"), result_rows(os.path.join(a.reference, "exp"))
    assert len(rows) == 4 and rows == reference, f"results.csv differs from the --jobs 2 run:\n{rows}\n{reference}"
    same = subprocess.run([exe, "diff", "city.h5", os.path.join(a.reference, "city.h5")], capture_output=True, text=True)
    assert same.returncode == 0, f"the merged map differs from the --jobs 2 run's:\n{same.stdout}{same.stderr}"
    assert not os.path.exists("failing.h5"), "a plan whose build failed must not write its merged map"
    assert stamps == result_stamps("exp"), "the resumed run rewrote finished results"
    if a.engine == "slurm":
        logs = sorted(glob.glob(os.path.join("scripts_exp", "logs", "*_*_*.log")))
        second = [l for l in logs if open(l).read().startswith("job ") and "reused" in open(l).read()]
        assert len(second) == 8, f"the resubmitted experiment's 8 tasks must report their jobs reused, found {len(second)} of {logs}"
    print(f"{a.engine}: results.csv ({len(rows)} runs) and the merged map equal the --jobs 2 run's; failure and resume as expected")


if __name__ == "__main__":
    main()
