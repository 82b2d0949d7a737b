#!/usr/bin/python3
"""Where the milliseconds of a whole `steadymap build` or `steadymap localize` go.

Runs the command under `perf record --call-graph dwarf`, then gives every sample to the first frame,
from the leaf up, that belongs to a stage of the pipeline (read and decode, deskew, labels, the
partition's ground / clusters / tracking, scan NDT, scoring, refinement, resampling, carving, ...).
Library code (libm, libc, the kernel) is thus charged to the stage that called it. Prints a markdown
table of CPU milliseconds per scan per stage and the threads that spent them, beside the wall time.

    bench/profile_stages.py [--freq HZ] [--keep perf.data] [--within REGEX] -- build/bin/steadymap localize --map M ...

The number of scans is read from the command's summary (`scans N` of build, the status counts of
localize) or given with --scans. Needs `perf` (Debian package linux-perf) and a RelWithDebInfo
build (symbols). perf's sampling costs a few per cent of the run time.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile
import time

# First match from the leaf upwards wins; order matters only for frames that match several. No
# library patterns (zlib, HDF5, std::): their frames fall through to the project code that called them.
STAGES = [
    ("localize: scoring", r"MeasurementModel::|score_particles|FilterPhase::score"),
    ("localize: refinement", r"refine|PoseRefinement"),
    ("localize: scan NDT", r"ScanNdtBuilder|build_scan_ndt|scan_cells"),
    ("localize: resampling", r"resampl|Particles::|systematic"),
    ("localize: predict", r"MotionModel|NdtMcl::predict"),
    ("localize: other filter", r"NdtMcl::|ndt_mcl|StatusTracker|weighted_estimate|WorkerPool"),
    ("partition: tracking (cluster ICP)", r"register_translation|ClusterTracker|point_information"),
    ("partition: clusters", r"cluster_points"),
    ("partition: ground", r"segment_ground|level_points|fit_slope|GroundSegment"),
    ("partition: other", r"DynamicFilter|Partitioner|MethodFilter|^(?!std::)[^(<]*partition"),
    ("labels: auto labeller", r"auto_label|AutoLabel|footprint"),
    ("labels: read", r"ScanLabels|read_label"),
    ("deskew", r"deskew|SweepTiming"),
    ("read and decode", r"read_velodyne|read_file_bytes|hdl32_ring|decode_point|read_scan|png|loadPCD|Source::"),
    ("build: carving", r"carve|CarveWorker|apply_free|traverse_voxels|gaussian_free_update|prepare_ray_gaussian"),
    ("build: hits and cells", r"NdtOmBuilder|merge_statistics|NdtCell|BlockMap|drops_statistics|clamp_log_odds"),
    ("build: archive write", r"ArchiveWriter|export_tile|flush_final"),
    ("map load", r"NdtMapView|ArchiveReader|read_archive|load_map"),
    ("output and evaluation", r"write_tum|log_line|evaluate|write_text"),
    ("start-up (loader)", r"^_dl_|dl_main"),
]


def scans_of(stdout):
    m = re.search(r"^scans (\d+)", stdout, re.M)
    if m:
        return int(m.group(1))
    m = re.search(r"tracking (\d+), initializing (\d+), lost (\d+)", stdout)
    if m:
        return sum(int(g) for g in m.groups())
    return 0


def samples(perf_data):
    """Yields (tid, [symbol, ...] leaf first) per sample."""
    out = subprocess.run(["perf", "script", "-i", perf_data, "-F", "tid,ip,sym"], capture_output=True, text=True,
                         check=True).stdout
    tid, frames = None, []
    for line in out.splitlines() + [""]:
        if not line.strip():
            if tid is not None:
                yield tid, frames
            tid, frames = None, []
        elif line[0] != "\t" and tid is None:
            tid = int(line.split()[0])
        else:
            parts = line.split(None, 1)
            frames.append(parts[1] if len(parts) > 1 else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--freq", type=int, default=499, help="samples per second and thread (default 499)")
    ap.add_argument("--scans", type=int, default=0, help="scans of the run (default: from its summary)")
    ap.add_argument("--keep", default="", help="keep perf's data in this file")
    ap.add_argument("--detail", action="append", default=[], help="also list the leaf symbols of this stage")
    ap.add_argument("--within", action="append", default=[],
                    help="also the CPU ms per scan of the samples with a frame matching this regex (repeatable), "
                         "e.g. 'Partitioner::classify' for the partition f_d alone, without the auto labeller's "
                         "ground and clusters")
    ap.add_argument("command", nargs=argparse.REMAINDER, help="-- the command")
    a = ap.parse_args()
    cmd = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not cmd:
        ap.error("expected the command after --")
    data = a.keep or tempfile.mktemp(suffix=".perf.data")
    t0 = time.monotonic()
    run = subprocess.run(["perf", "record", "-q", "-F", str(a.freq), "--call-graph", "dwarf,16384", "-o", data] + cmd,
                         capture_output=True, text=True)
    wall = time.monotonic() - t0
    if run.returncode != 0:
        sys.stderr.write(run.stdout + run.stderr)
        sys.exit(f"profile_stages: the command exited with {run.returncode}")
    scans = a.scans or scans_of(run.stdout)
    if scans <= 0:
        sys.exit("profile_stages: found no scan count in the command's output; give --scans N")
    compiled = [(name, re.compile(rx)) for name, rx in STAGES]
    per_stage = collections.Counter()
    threads = collections.defaultdict(set)
    other = collections.Counter()
    leaves = collections.defaultdict(collections.Counter)
    tids = []
    total = 0
    within = [re.compile(rx) for rx in a.within]
    within_n = [0] * len(within)
    for tid, frames in samples(data):
        for k, rx in enumerate(within):
            within_n[k] += any(rx.search(f) for f in frames)
        if tid not in tids:
            tids.append(tid)
        total += 1
        stage = next((name for f in frames for name, rx in compiled if rx.search(f)), None)
        if stage is None:
            stage = "other"
            other[frames[0] if frames else "?"] += 1
        per_stage[stage] += 1
        leaves[stage][frames[0] if frames else "?"] += 1
        threads[stage].add(tids.index(tid))
    if not a.keep:
        os.remove(data)
    ms = lambda n: 1e3 * n / a.freq / scans
    print(f"command: {' '.join(os.path.basename(cmd[0]) if i == 0 else c for i, c in enumerate(cmd))}")
    print(f"scans {scans}, wall {wall:.2f} s under perf = {1e3 * wall / scans:.2f} ms per scan, "
          f"CPU {total / a.freq:.2f} s = {ms(total):.2f} ms per scan over {len(tids)} thread(s)\n")
    print("| stage | CPU ms per scan | share | threads (0 = main) |")
    print("|---|---|---|---|")
    for name, n in per_stage.most_common():
        print(f"| {name} | {ms(n):.3f} | {100.0 * n / total:.1f} % | {', '.join(str(t) for t in sorted(threads[name]))} |")
    for rx, n in zip(a.within, within_n):
        print(f"\nwithin {rx}: {ms(n):.3f} CPU ms per scan ({100.0 * n / max(1, total):.1f} %)")
    for name in a.detail:
        print(f"\n{name}, by leaf symbol: " + "; ".join(f"{s} {100.0 * n / total:.1f} %" for s, n in leaves[name].most_common(8)))
    if other:
        print("\nother, by leaf symbol: " + "; ".join(f"{s} {100.0 * n / total:.1f} %" for s, n in other.most_common(6)))


if __name__ == "__main__":
    main()
