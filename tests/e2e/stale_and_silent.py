#!/usr/bin/python3 -s
"""On the tiny data set: nothing left behind, clean interrupts, and "say when localisation did
not work".

Usage: stale_and_silent.py --steadymap BIN --data TINY_DATA --work DIR

Cases (each must hold; the fingerprints of experiment jobs are tested in experiment_tiny.cmake):
  build SIGTERM / SIGINT     killed after its first checkpoint: exit 143 / 130, no *.tmp-* anywhere,
                             no OUT.lock
  localize --log <folder>    exit 2, no -o left
  localize no overlap        a --reference 1e6 s later than the traversal: exit 2, no -o left
  localize outside the map   a --reference 10 km off: a warning with the start's distance to the map;
                             with --strict exit 1 and nothing written
  simulate, 64 KiB file limit exit 2 and the output folder it created is gone
"""
import argparse
import os
import resource
import shutil
import signal
import subprocess
import sys
import time


def run(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=300, **kw)


def temporaries(folder):
    return [os.path.join(r, n) for r, _, names in os.walk(folder) for n in names if ".tmp-" in n]


def interrupt_build(opts, traversal, work, sig):
    out = os.path.join(work, f"build_{sig.name}.h5")
    argv = [opts.steadymap, "build", "--traversal", traversal, "--map-type", "baseline", "--quiet",
            "--checkpoint-every", "20", "-o", out]
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    state = out + ".checkpoint/state.bin"
    while not os.path.exists(state) and proc.poll() is None:
        time.sleep(0.01)
    time.sleep(0.3)
    if proc.poll() is not None:
        return [f"build {sig.name}: finished before the signal; nothing tested"]
    proc.send_signal(sig)
    proc.wait(timeout=60)
    problems = []
    if proc.returncode != 128 + sig.value:
        problems.append(f"build {sig.name}: exit status {proc.returncode}, expected {128 + sig.value}")
    left = temporaries(work)
    if left:
        problems.append(f"build {sig.name}: left temporaries {left}")
    if os.path.exists(out + ".lock"):
        problems.append(f"build {sig.name}: left its lock file {out}.lock")
    print(f"  build {sig.name}: exit {proc.returncode}, temporaries left: {len(left)}, lock left: {os.path.exists(out + '.lock')}")
    return problems


def shifted_reference(traversal, path, dt=0.0, dx=0.0):
    with open(os.path.join(traversal, "truth", "poses_velodyne.tum")) as f, open(path, "w") as out:
        for line in f:
            v = line.split()
            if len(v) != 8 or line.startswith("#"):
                continue
            out.write(f"{float(v[0]) + dt:.6f} {float(v[1]) + dx} " + " ".join(v[2:]) + "\n")
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    for name in ("--steadymap", "--data", "--work"):
        ap.add_argument(name, required=True)
    opts = ap.parse_args()
    work = os.path.abspath(opts.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    t0, t1 = [e.path for e in sorted(os.scandir(opts.data), key=lambda e: e.name) if e.is_dir()][:2]
    problems = []
    for sig in (signal.SIGTERM, signal.SIGINT):
        problems += interrupt_build(opts, t0, work, sig)

    map_h5 = os.path.join(work, "map.h5")
    run([opts.steadymap, "build", "--traversal", t0, "--map-type", "baseline", "--max-scans", "150", "--quiet",
         "-o", map_h5], check=True)
    loc = [opts.steadymap, "localize", "--map", map_h5, "--traversal", t1, "--method", "baseline", "--particles", "50",
           "--max-scans", "20", "--quiet"]

    def expect(name, argv, status, message, absent):
        p = run(argv)
        text = p.stdout + p.stderr
        bad = []
        if p.returncode != status:
            bad.append(f"exit status {p.returncode}, expected {status}")
        if message not in text:
            bad.append(f"output lacks {message!r}")
        bad += [f"left {a}" for a in absent if os.path.exists(a)]
        print(f"  {name}: exit {p.returncode}: {text.strip().splitlines()[-1][:160] if text.strip() else ''}")
        return [f"{name}: " + "; ".join(bad) + f"\n    output: {text.strip()[-600:]}"] if bad else []

    est = os.path.join(work, "est.tum")
    logdir = os.path.join(work, "a_folder")
    os.makedirs(logdir)
    problems += expect("localize --log <folder>", loc + ["--log", logdir, "-o", est], 2, "a_folder", [est])
    late = shifted_reference(t1, os.path.join(work, "late.tum"), dt=1e6)
    problems += expect("localize no overlap", loc + ["--reference", late, "-o", est], 2, "reference trajectory", [est])
    far = shifted_reference(t1, os.path.join(work, "far.tum"), dx=10000.0)
    problems += expect("localize outside the map", loc + ["--reference", far, "-o", est], 0,
                       "m from the nearest map cell, outside the map", [])
    os.remove(est)
    problems += expect("localize outside the map --strict", loc + ["--reference", far, "--strict", "-o", est], 1,
                       "localisation did not work", [est])

    sim = os.path.join(work, "sim_fail")
    p = subprocess.run([opts.steadymap, "simulate", "--preset", "tiny", "--days", "1", "--quiet", "--out", sim],
                       capture_output=True, text=True, errors="replace", timeout=300,
                       preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (64 << 10, 64 << 10)))
    print(f"  simulate, 64 KiB file-size limit: exit {p.returncode}, folder left: {os.path.exists(sim)}")
    if p.returncode != 2 or os.path.exists(sim):
        problems.append(f"simulate: exit {p.returncode} (expected 2), folder left: {os.path.exists(sim)}: {p.stderr[-300:]}")

    assert not problems, "FAILED:\n" + "\n".join(problems)
    print("all cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
