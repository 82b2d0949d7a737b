#!/usr/bin/python3 -s
"""Both localiser profiles through `steadymap localize` on the tiny data set: the same TUM bytes
with 1 and 2 threads, and the bytes recorded before the scoring was vectorised.

Usage: localize_golden.py --steadymap BIN --data TINY_DATA --work DIR [--record]

The map is the first traversal's baseline map from the simulator's truth poses (`--poses truth`),
the second traversal is localised with `--method baseline` (no partition), so that the estimates
depend on the scans, the INS and the truth poses only, not on the simulated radar ground truth or
the partition. The paper profile (configs/localizer_paper.yaml) and the steadymap profile (the
defaults) each run with --threads 1 and 2: their TUM files must be byte-identical (determinism).

The golden digests pin the estimates of today's scoring on today's tiny world. They apply only to
the inputs they were recorded from, which the test fingerprints: SHA-256 of the files read (both
traversals' scans, stamps and extrinsics, the mapping traversal's truth poses, the other's ins.csv). When the simulator changes the tiny
world, the fingerprint differs and the golden comparison is reported as not applicable (the
thread-count comparison still runs and can still fail); the toy-world golden of the same profiles
(tests/pipeline/localizer_golden_test.cc) pins the implementation on inputs no simulator change
touches. To re-record for a new world, run this script with --record on a build of the commit
before the scoring's vectorisation and on the current build: the digests must agree.
"""
import argparse
import hashlib
import os
import shutil
import sys

from e2e_util import check, run

SCANS = "250"  # of the localised traversal: both profiles have converged by then on the tiny world
# Recorded 2026-12-25 with --record from a build of commit 881db99 (the scoring before its
# vectorisation), on the tiny world `simulate --preset tiny` wrote from that build.
INPUTS = "310c9ea5dba5110c0f4ad9a785f40541fb484fa8ea18fbc3af6278eb448ec29b"
GOLDEN = {"paper": "cbb84ef2136780127bfd65ff2d6f11f6694ae314a78472441c7f7f830f1058d0",
          "steadymap": "f61aa8d6be5e71468f079bef2a09ce9239b4856ffb439f3b676778f19d23fda7"}


def sha256_of(data, paths):
    h = hashlib.sha256()
    for p in paths:
        h.update(os.path.relpath(p, data).encode())
        with open(p, "rb") as f:
            h.update(f.read())
    return h.hexdigest()


def input_files(data, mapping, other):
    """What the build and the localisation read: scans, stamps, extrinsics, truth poses, INS."""
    files = []
    for t, extra in ((mapping, ["truth/poses_velodyne.tum"]), (other, ["gps/ins.csv"])):
        base = os.path.join(data, t)
        for part in ("velodyne_left", "extrinsics"):
            for root, _, names in os.walk(os.path.join(base, part)):
                files += [os.path.join(root, n) for n in names]
        files += [os.path.join(base, f) for f in ["velodyne_left.timestamps"] + extra]
    return sorted(files)


def main():
    ap = argparse.ArgumentParser()
    for name in ("--steadymap", "--data", "--work", "--source"):
        ap.add_argument(name, required=True)
    ap.add_argument("--record", action="store_true", help="print the digests instead of comparing them")
    opts = ap.parse_args()
    shutil.rmtree(opts.work, ignore_errors=True)
    os.makedirs(opts.work)
    names = sorted(n for n in os.listdir(opts.data) if n.endswith("-radar-oxford-10k"))
    check(len(names) >= 2, f"expected two traversals in {opts.data}, found {names}")
    mapping, other = names[0], names[1]
    inputs = sha256_of(opts.data, input_files(opts.data, mapping, other))
    map_h5 = os.path.join(opts.work, "truth_map.h5")
    run([opts.steadymap, "build", "--traversal", os.path.join(opts.data, mapping), "--map-type", "baseline",
         "--poses", "truth", "-q", "-o", map_h5])
    digests = {}
    for profile, config in (("paper", [os.path.join(opts.source, "configs", "localizer_paper.yaml")]), ("steadymap", [])):
        tum = {}
        for threads in ("1", "2"):
            out = os.path.join(opts.work, f"{profile}_t{threads}.tum")
            run([opts.steadymap, "localize", "--map", map_h5, "--traversal", os.path.join(opts.data, other),
                 "--method", "baseline", "--max-scans", SCANS, "--threads", threads, "-q", "-o", out]
                + (["--config"] + config if config else []))
            with open(out, "rb") as f:
                tum[threads] = f.read()
        assert len(tum["1"]) > 0 and tum["1"].count(b"\n") == int(SCANS), f"{profile}: expected {SCANS} estimates"
        assert tum["1"] == tum["2"], f"{profile} profile: the TUM of --threads 1 and 2 differ"
        digests[profile] = hashlib.sha256(tum["1"]).hexdigest()
        print(f"  {profile}: {digests[profile]}")
    print(f"  inputs: {inputs}")
    if opts.record:
        return
    if inputs != INPUTS:
        print("  the tiny world's inputs are not the ones the golden digests were recorded from: "
              "golden comparison not applicable (threads compared; the toy-world golden test pins the scoring)")
        return
    for profile, golden in GOLDEN.items():
        assert digests[profile] == golden, f"{profile} profile: the estimates differ from the recorded ones"


if __name__ == "__main__":
    main()
