"""What the end-to-end scripts share: their arguments and a fresh work folder, running a command that
must succeed, and a check that fails the test with its message."""
import argparse
import os
import shutil
import subprocess


def arguments(*extra):
    """--steadymap BIN --data TINY_DATA --work DIR (and each of `extra`, e.g. "--source"), all
    required; the work folder is emptied."""
    ap = argparse.ArgumentParser()
    for name in ("--steadymap", "--data", "--work") + extra:
        ap.add_argument(name, required=True)
    opts = ap.parse_args()
    shutil.rmtree(opts.work, ignore_errors=True)
    os.makedirs(opts.work)
    return opts


def run(argv):
    """Runs argv; its standard output. A non-zero exit fails the test with both outputs."""
    proc = subprocess.run(argv, capture_output=True, text=True, errors="replace")
    assert proc.returncode == 0, f"failed ({proc.returncode}): {' '.join(argv)}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def check(cond, message):
    assert cond, "FAIL: " + message
