"""Progress without a terminal: `build`, `localize`, `simulate` and `experiment` with stderr
in a pipe write plain lines with the rate and the ETA and never a carriage return; --quiet writes no
progress at all (simulate and experiment: nothing on stderr). `-q --help` still prints the help, and
-q on a command without its own silences its standard output."""
import os
import re
import subprocess
import sys

from e2e_util import arguments


def main():
    opts = arguments()
    traversal = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data) if os.path.isdir(os.path.join(opts.data, d)))[0]
    map_h5 = os.path.join(opts.work, "map.h5")
    experiment_yaml = os.path.join(opts.work, "experiment.yaml")
    with open(experiment_yaml, "w") as f:  # 4 jobs: a map, a score, a ground truth, a run, all cut short
        f.write("map_types: [baseline]\nmethods: [baseline]\nparticles: 200\nseed: 1\nthreads_per_job: 1\n"
                "build_args: [--max-scans, \"60\"]\nlocalize_args: [--max-scans, \"20\"]\n")
    runs = {
        "build": [opts.steadymap, "build", "--traversal", traversal, "--map-type", "baseline", "--max-scans", "60", "-o", map_h5],
        "localize": [opts.steadymap, "localize", "--map", map_h5, "--traversal", traversal, "--method", "baseline",
                     "--max-scans", "20", "--init", "gaussian", "-o", os.path.join(opts.work, "est.tum")],
        "simulate": [opts.steadymap, "simulate", "--preset", "tiny", "--days", "1", "--no-raw-png", "--threads", "2",
                     "--out", os.path.join(opts.work, "sim")],
        # --require-fresh: the quiet run runs its jobs too (instead of reusing the first run's).
        "experiment": [opts.steadymap, "experiment", "--config", experiment_yaml, "--data", opts.data, "--jobs", "2",
                       "--require-fresh", "--out", os.path.join(opts.work, "exp")],
    }
    strict_quiet = {"simulate", "experiment"}  # -q: stderr empty (no errors here)
    problems = []
    for name, argv in runs.items():
        for quiet in (False, True):
            proc = subprocess.run(argv + (["--quiet"] if quiet else []), stdin=subprocess.DEVNULL, capture_output=True, text=True)
            assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
            if "\r" in proc.stderr or "\r" in proc.stdout:
                problems.append(f"{name}{' --quiet' if quiet else ''}: a carriage return in output to a pipe")
            lines = [l for l in proc.stderr.splitlines() if l.startswith(name + ": ")]
            if quiet and lines:
                problems.append(f"{name} --quiet: progress lines {lines}")
            if quiet and name in strict_quiet and proc.stderr:
                problems.append(f"{name} --quiet: expected nothing on stderr, found {proc.stderr!r}")
            if not quiet and not any("/s" in l and "ETA" in l for l in lines):
                problems.append(f"{name}: expected a progress line with rate and ETA, found stderr {proc.stderr!r}")
            if not quiet and name == "simulate" and not any(re.search(r"ETA \d+ s, 1/1 \S+-radar-oxford-10k$", l) for l in lines):
                problems.append(f"simulate: expected the traversal (1/1 <name>) in the progress, found {lines}")
            if name == "simulate" and "[1/1] " not in proc.stdout:
                problems.append(f"simulate: expected the traversal's summary ([1/1] <name>: ...) on stdout, found {proc.stdout!r}")
            if name == "experiment":
                if "jobs: reused 0 job(s)" not in proc.stdout:
                    problems.append(f"experiment: expected the counts on stdout, found {proc.stdout!r}")
                if not quiet and "[experiment] reused 0 job(s)" not in proc.stderr:
                    problems.append(f"experiment: expected the counts line on stderr, found {proc.stderr!r}")
                if not quiet and not any(l.startswith("experiment: 4/4 jobs") for l in lines):
                    problems.append(f"experiment: expected the final line of the 4 jobs, found {lines}")

    # -q --help prints the help (the silencing starts once the command line parsed); -q alone silences.
    for argv in (["inspect", "-q", "--help"], ["inspect", "--help", "-q"], ["diff", "--quiet", "--help"]):
        proc = subprocess.run([opts.steadymap] + argv, stdin=subprocess.DEVNULL, capture_output=True, text=True)
        if proc.returncode != 0 or "Usage:" not in proc.stdout or argv[0] not in proc.stdout:
            problems.append(f"{' '.join(argv)}: expected exit 0 and the usage on stdout, found exit {proc.returncode}, "
                            f"stdout {proc.stdout!r}, stderr {proc.stderr!r}")
    proc = subprocess.run([opts.steadymap, "inspect", "-q", map_h5], stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if proc.returncode != 0 or proc.stdout or proc.stderr:
        problems.append(f"inspect -q: expected exit 0 and no output, found exit {proc.returncode}, {proc.stdout!r}, {proc.stderr!r}")
    proc = subprocess.run([opts.steadymap, "inspect", "-q"], stdin=subprocess.DEVNULL, capture_output=True, text=True)
    if proc.returncode != 2 or "usage error" not in proc.stderr:
        problems.append(f"inspect -q (no map): expected a usage error (exit 2), found exit {proc.returncode}, {proc.stderr!r}")
    assert not problems, "progress_plain FAILED:\n" + "\n".join(problems)
    print("progress_plain: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
