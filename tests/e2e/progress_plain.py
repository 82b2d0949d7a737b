"""Progress without a terminal (issue 20): `build` and `localize` with stderr in a pipe write plain
lines with the rate and the ETA and never a carriage return; --quiet writes no progress at all."""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steadymap", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    opts = ap.parse_args()
    shutil.rmtree(opts.work, ignore_errors=True)
    os.makedirs(opts.work)
    traversal = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data) if os.path.isdir(os.path.join(opts.data, d)))[0]
    map_h5 = os.path.join(opts.work, "map.h5")
    runs = {
        "build": [opts.steadymap, "build", "--traversal", traversal, "--map-type", "baseline", "--max-scans", "60", "-o", map_h5],
        "localize": [opts.steadymap, "localize", "--map", map_h5, "--traversal", traversal, "--method", "baseline",
                     "--max-scans", "20", "--init", "gaussian", "-o", os.path.join(opts.work, "est.tum")],
    }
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
            if not quiet and not any("/s" in l and "ETA" in l for l in lines):
                problems.append(f"{name}: expected a progress line with rate and ETA, found stderr {proc.stderr!r}")
    assert not problems, "progress_plain FAILED:\n" + "\n".join(problems)
    print("progress_plain: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
