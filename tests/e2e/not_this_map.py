#!/usr/bin/python3 -s
"""Localisation that is not in this map says so, through the CLI on the tiny data set.

Usage: not_this_map.py --steadymap BIN --data TINY_DATA --work DIR

A map of the data set's first traversal; then `localize --strict --json` of
  same world    the data set's second traversal (another day): exit 0, the estimate written, the
                on-map share and the points' median match in the JSON summary, both above their
                thresholds (the summary names them);
  other world   a traversal of another seed's world (the same UTM origin, so its positions lie on
                the map): exit 1, "does not match the map", its median match below the threshold,
                nothing written;
  km away       the second traversal with its INS 5 km further north: exit 1 before localising,
                "is not on this map", on-map share 0, nothing written.
"""
import json
import os
import subprocess
import sys

from e2e_util import arguments, run

SCANS = "300"  # of each localised traversal: converged after ~40, the rest is the median's


def localize(opts, map_h5, traversal, out):
    argv = [opts.steadymap, "localize", "--map", map_h5, "--traversal", traversal, "--max-scans", SCANS, "--quiet",
            "--strict", "--json", "-o", out]
    proc = subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=300)
    try:
        summary = json.loads(proc.stdout)
    except json.JSONDecodeError:
        raise AssertionError(f"no JSON summary ({proc.returncode}): {' '.join(argv)}\n{proc.stdout}\n{proc.stderr}")
    print(f"  {os.path.basename(out)}: exit {proc.returncode}, on_map_share {summary['on_map_share']}, "
          f"match_fraction_median {summary['match_fraction_median']}, failure {summary['failure']!r}")
    return proc, summary


def shifted_north(traversal, out, metres):
    """The traversal with its INS (and GPS) northing moved by `metres`: the scans linked, gps/ rewritten."""
    os.makedirs(os.path.join(out, "gps"))
    for name in os.listdir(traversal):
        if name != "gps":
            os.symlink(os.path.join(os.path.abspath(traversal), name), os.path.join(out, name))
    for name in ("ins.csv", "gps.csv"):
        with open(os.path.join(traversal, "gps", name)) as f, open(os.path.join(out, "gps", name), "w") as o:
            header = f.readline()
            o.write(header)
            col = header.strip().split(",").index("northing")
            for line in f:
                v = line.rstrip("\n").split(",")
                v[col] = f"{float(v[col]) + metres:.6f}"
                o.write(",".join(v) + "\n")
    return out


def main():
    opts = arguments()
    work = os.path.abspath(opts.work)
    first, second = [e.path for e in sorted(os.scandir(opts.data), key=lambda e: e.name) if e.is_dir()][:2]
    map_h5 = os.path.join(work, "map.h5")
    run([opts.steadymap, "build", "--traversal", first, "--map-type", "static", "--quiet", "-o", map_h5])
    other = os.path.join(work, "other_world")
    run([opts.steadymap, "simulate", "--preset", "tiny", "--seed", "2", "--days", "1", "--no-raw-png", "--quiet",
         "--out", other])
    other_traversal = [e.path for e in os.scandir(other) if e.is_dir()][0]

    same_out = os.path.join(work, "same.tum")
    proc, s = localize(opts, map_h5, second, same_out)
    assert proc.returncode == 0, f"same world: exit {proc.returncode}, expected 0: {proc.stderr[-600:]}"
    assert s["written"] and os.path.exists(same_out), "same world: the estimate was not written"
    assert s["failure"] == "", f"same world: failure {s['failure']!r}"
    assert s["on_map_share"] >= s["min_on_map_share"], f"same world: on_map_share {s['on_map_share']}"
    assert s["on_map_positions"] == int(SCANS) and s["on_map_position_source"] == "INS", f"same world: {s['on_map_positions']} positions from {s['on_map_position_source']!r}"
    assert s["match_fraction_median"] is not None and s["match_fraction_median"] >= s["min_match_fraction"], f"same world: match_fraction_median {s['match_fraction_median']} below {s['min_match_fraction']}"
    assert 0 < s["match_fraction_scans"] <= int(SCANS), f"same world: match_fraction_scans {s['match_fraction_scans']}"

    other_out = os.path.join(work, "other.tum")
    proc, s = localize(opts, map_h5, other_traversal, other_out)
    assert proc.returncode == 1, f"other world: exit {proc.returncode}, expected 1: {proc.stderr[-600:]}"
    assert "does not match the map" in proc.stderr, f"other world: stderr lacks the reason: {proc.stderr[-600:]}"
    assert "does not match the map" in s["failure"], f"other world: failure {s['failure']!r}"
    assert s["on_map_share"] >= s["min_on_map_share"], f"other world: the same UTM origin, yet on_map_share {s['on_map_share']}"
    assert s["match_fraction_median"] is not None and s["match_fraction_median"] < s["min_match_fraction"], f"other world: match_fraction_median {s['match_fraction_median']}"
    assert not s["written"] and not os.path.exists(other_out), "other world: an estimate was written"

    far = shifted_north(second, os.path.join(work, "km_away"), 5000.0)
    far_out = os.path.join(work, "far.tum")
    proc, s = localize(opts, map_h5, far, far_out)
    assert proc.returncode == 1, f"km away: exit {proc.returncode}, expected 1: {proc.stderr[-600:]}"
    assert "is not on this map" in proc.stderr and "is not on this map" in s["failure"], f"km away: the reason is missing: {proc.stderr[-600:]}"
    assert s["on_map_share"] == 0.0 and s["on_map_positions"] == int(SCANS), f"km away: on_map_share {s['on_map_share']}"
    assert s["scans"] == 0 and s["match_fraction_median"] is None, "km away: localised although not on the map"
    assert not s["written"] and not os.path.exists(far_out), "km away: an estimate was written"
    print("all cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
