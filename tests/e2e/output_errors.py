#!/usr/bin/python3 -s
"""Every command that writes gives a clear error on a full disk and on a read-only
folder, exits with status 2 (not a signal), and leaves nothing at its destination.

Usage: output_errors.py --steadymap BIN --data TINY_DATA --work DIR

Three kinds of broken destination, each a fresh folder:
  full       a 1 MiB tmpfs filled to the last byte        -> "No space left on device"
  read-only  a tmpfs mounted read-only                     -> "Read-only file system"
  fsize      RLIMIT_FSIZE of 1 KiB (setrlimit, no mount)  -> "File too large"
The two tmpfs kinds need mount(2) (root in CI and here); without it they are reported as skipped and
the test still fails unless the fsize kind, which needs no privilege, passed for every command.
The mounts are made in a private mount namespace (the script re-runs itself under `unshare -m`
when it can), so a killed test leaves no mount behind. Empty folders a command created before its
first write failed (simulate's and experiment's output folders) are not counted as output.
"""
import argparse
import os
import resource
import shutil
import subprocess
import sys


def files_under(folder):
    out = []
    for root, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(root, n), folder) for n in names]
    return sorted(out)


def in_private_mount_namespace():
    """Re-executes this script under `unshare -m --propagation private` once, when unshare works."""
    if os.environ.get("STEADYMAP_TEST_UNSHARED") == "1" or not shutil.which("unshare"):
        return
    if subprocess.run(["unshare", "-m", "true"], capture_output=True).returncode != 0:
        return
    os.environ["STEADYMAP_TEST_UNSHARED"] = "1"
    os.execvp("unshare", ["unshare", "-m", "--propagation", "private", sys.executable, "-s"] + sys.argv)


def umount(folder):
    r = subprocess.run(["umount", folder], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"umount {folder} failed: {r.stderr.strip()}")


def mount_tmpfs(folder, size, read_only=False):
    os.makedirs(folder, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", folder], capture_output=True, text=True)
    if r.returncode != 0:
        return False
    if read_only and subprocess.run(["mount", "-o", "remount,ro", folder], capture_output=True).returncode != 0:
        umount(folder)
        return False
    return True


def fill(folder):
    """Writes a filler file until the file system is full (the filler is the only file there)."""
    filler = os.path.join(folder, "filler")
    subprocess.run(["dd", "if=/dev/zero", f"of={filler}", "bs=4096"], capture_output=True)
    subprocess.run(["dd", "if=/dev/zero", f"of={filler}", "bs=1", "oflag=append", "conv=notrunc"], capture_output=True)
    if os.statvfs(folder).f_bavail != 0:
        sys.exit(f"could not fill {folder}: {os.statvfs(folder).f_bavail} blocks still free")


def commands(data, traversals, map_h5, config, dest):
    t0, t1 = traversals
    with open(os.path.join(t0, "velodyne_left.timestamps")) as f:
        twentieth_scan = [line.split()[0] for line in f if line.strip()][19]
    return {
        "build": ["build", "--traversal", t0, "--map-type", "baseline", "--max-scans", "150", "--quiet",
                  "-o", f"{dest}/map.h5"],
        "localize": ["localize", "--map", map_h5, "--traversal", t1, "--method", "baseline", "--particles", "50",
                     "--max-scans", "400", "--quiet", "-o", f"{dest}/est.tum"],
        "simulate": ["simulate", "--preset", "tiny", "--days", "1", "--quiet", "--out", f"{dest}/sim"],
        "experiment": ["experiment", "--config", config, "--data", data, "--out", f"{dest}/exp", "--plan-only"],
        "render": ["render", map_h5, "-o", f"{dest}/map.png"],
        "export-ply": ["export", map_h5, "--format", "ply", "-o", f"{dest}/map.ply"],
        "export-bt": ["export", map_h5, "--format", "bt", "-o", f"{dest}/map.bt"],
        "export-pcd": ["export", map_h5, "--format", "pcd", "-o", f"{dest}/map.pcd"],
        "export-beluga": ["export", map_h5, "--format", "beluga", "-o", f"{dest}/map_beluga.h5"],
        "cloud": ["cloud", "--traversal", t0, "--to", twentieth_scan, "-o", f"{dest}/cloud.pcd"],
    }


def check(name, kind, argv, dest, before, want, limit_fsize=False):
    def preexec():
        if limit_fsize:
            resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

    try:
        proc = subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=120, preexec_fn=preexec)
    except subprocess.TimeoutExpired:
        return f"{kind} {name}: timed out"
    said = (proc.stdout + proc.stderr).strip().splitlines()
    last = said[-1] if said else ""
    problems = []
    if proc.returncode != 2:
        problems.append(f"exit status {proc.returncode}, expected 2")
    if want not in proc.stderr:
        problems.append(f"message lacks '{want}'")
    if dest not in proc.stderr:
        problems.append(f"message does not name the destination folder {dest}")
    left = [f for f in files_under(dest) if f not in before]
    if left:
        problems.append(f"left behind: {left}")
    print(f"  {kind:9} {name:11} status {proc.returncode}: {last[:150]}")
    return f"{kind} {name}: " + "; ".join(problems) + f"\n    output: {last}" if problems else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steadymap", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    opts = ap.parse_args()
    in_private_mount_namespace()
    work = os.path.abspath(opts.work)
    for sub in ("full", "ro"):  # left by a run outside a private namespace
        if os.path.ismount(os.path.join(work, sub)):
            umount(os.path.join(work, sub))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    traversals = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data)
                        if os.path.isdir(os.path.join(opts.data, d)))[:2]
    map_h5 = os.path.join(work, "map.h5")
    subprocess.run([opts.steadymap, "build", "--traversal", traversals[0], "--map-type", "baseline", "--max-scans",
                    "150", "--quiet", "-o", map_h5], check=True, capture_output=True)
    config = os.path.join(work, "experiment.yaml")
    with open(config, "w") as f:
        f.write("map_types: [baseline]\nmethods: [baseline]\nparticles: 50\nseed: 1\nthreads_per_job: 1\n")

    failures, passed, skipped = [], {}, []
    kinds = [("full", "No space left on device"), ("read-only", "Read-only file system"), ("fsize", "File too large")]
    for kind, want in kinds:
        dest = os.path.join(work, {"full": "full", "read-only": "ro", "fsize": "fsize"}[kind])
        if kind == "fsize":
            os.makedirs(dest)
        elif not mount_tmpfs(dest, "1m", read_only=(kind == "read-only")):
            skipped.append(kind)
            print(f"  {kind}: mount(2) not permitted here, skipped")
            continue
        if kind == "full":
            fill(dest)
        before = files_under(dest)
        try:
            for name in commands(opts.data, traversals, map_h5, config, dest):
                # A folder per command (directories take no blocks on tmpfs); a read-only one cannot have any.
                folder = dest if kind == "read-only" else os.path.join(dest, name)
                os.makedirs(folder, exist_ok=True)
                args = commands(opts.data, traversals, map_h5, config, folder)[name]
                problem = check(name, kind, [opts.steadymap] + args, dest, before, want, limit_fsize=(kind == "fsize"))
                if problem:
                    failures.append(problem)
                else:
                    passed[kind] = passed.get(kind, 0) + 1
        finally:
            if kind != "fsize":
                umount(dest)
    n = len(commands(opts.data, traversals, "", "", ""))
    print(f"passed: {passed} of {n} commands per kind; skipped kinds: {skipped or 'none'}")
    assert not failures, "FAILED:\n" + "\n".join(failures)
    assert passed.get("fsize", 0) == n, "FAILED: the fsize kind must pass for every command"
    return 0


if __name__ == "__main__":
    sys.exit(main())
