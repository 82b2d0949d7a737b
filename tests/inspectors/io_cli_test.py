#!/usr/bin/python3 -s
"""`steadymap diff / export / render / inspect` end to end, checked with h5py and numpy only.

Usage: io_cli_test.py STEADYMAP WRITE_SAMPLE_ARCHIVE WORK_DIR

- diff exits 0 for identical maps, 1 for maps that differ, 2 (with "not comparable") for
  incomparable ones;
- the beluga export has beluga's layout (resolution, cells, means, covariances) and exactly the
  occupied cells with a Gaussian, recomputed here from the archive with numpy;
- render writes a PNG whose IHDR size is what it printed;
- inspect --json carries the occupancy histogram and the per-submap storage size.
"""
import json
import os
import shutil
import struct
import subprocess
import sys

import h5py
import numpy as np


def run(args, expect):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}")
    return p


def expected_beluga(archive):
    """Occupied cells with a Gaussian (n >= min points, largest eigenvalue > 0), as SCHEMA.md derives them."""
    with h5py.File(archive, "r") as f:
        v = float(f["parameters"].attrs["voxel_size"])  # true scalars (format 2)
        min_points = int(f["parameters"].attrs["gaussian_min_points"])
        ratio = float(f["parameters"].attrs["gaussian_min_eigen_ratio"])
        keys, means, covs = [], [], []
        for a, b, c in f["index/tile_key"][...]:
            g = f["submaps"]["%d_%d_%d" % (a, b, c)]
            key, n, lo = g["cell_key"][...], g["n"][...].astype(np.float64), g["log_odds"][...]
            mean = (key + 0.5) * v + g["mean_offset"][...].astype(np.float64)
            xx, xy, xz, yy, yz, zz = g["scatter"][...].astype(np.float64).T
            scatter = np.stack([xx, xy, xz, xy, yy, yz, xz, yz, zz], -1).reshape(-1, 3, 3)
            for i in range(len(n)):
                if n[i] < min_points or lo[i] <= 0:
                    continue
                w, u = np.linalg.eigh(scatter[i] / (n[i] - 1))
                if w[-1] <= 0:
                    continue
                w = np.maximum(w, ratio * w[-1])
                keys.append(key[i]), means.append(mean[i]), covs.append(u @ np.diag(w) @ u.T)
    return v, np.array(keys), np.array(means), np.array(covs)


def check_beluga(steadymap, work, archive):
    out = os.path.join(work, "map_beluga.h5")
    run([steadymap, "export", archive, "--format", "beluga", "-o", out], 0)
    v, keys, means, covs = expected_beluga(archive)
    with h5py.File(out, "r") as f:
        assert set(f.keys()) == {"resolution", "cells", "means", "covariances"}, list(f.keys())
        assert f["resolution"].shape == () and abs(f["resolution"][()] - v) < 1e-12
        cells, mu, cov = f["cells"][...], f["means"][...], f["covariances"][...]
    assert cells.dtype.kind == "i" and cells.shape == (len(keys), 3), cells.shape
    assert mu.shape == (len(keys), 3) and cov.shape == (len(keys), 3, 3), (mu.shape, cov.shape)
    assert len(keys) > 0
    assert (cells == keys).all(), "cells differ from the archive's keys"
    assert (np.floor(mu / v).astype(int) == cells).all(), "a mean lies outside its cell (beluga: floor(p / resolution))"
    assert np.abs(mu - means).max() < 1e-9, np.abs(mu - means).max()
    assert np.abs(cov - covs).max() < 1e-9, np.abs(cov - covs).max()
    assert np.abs(cov - cov.transpose(0, 2, 1)).max() == 0
    print(f"beluga: {len(keys)} cells, resolution {v}")


def set_digest(f, submap):
    """Recomputes /index/digest of a submap after an edit (FNV-1a 64, formats/SCHEMA.md)."""
    h = 0xCBF29CE484222325
    for name in ["cell_key", "n", "mean_offset", "scatter", "log_odds", "class_points"]:
        for byte in f["submaps"][submap][name][...].tobytes():
            h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    row = [i for i, t in enumerate(f["index/tile_key"][...]) if "%d_%d_%d" % tuple(t) == submap][0]
    f["index/digest"][row] = h


def check_diff(steadymap, work, archive):
    run([steadymap, "diff", archive, archive], 0)
    changed = os.path.join(work, "changed.h5")
    shutil.copy(archive, changed)
    with h5py.File(changed, "r+") as f:
        f["submaps/0_0_0/log_odds"][0] = -3.0
    p = run([steadymap, "diff", "--json", archive, changed], 2)  # the digest refuses the edited submap
    assert "/submaps/0_0_0" in p.stderr and "digest" in p.stderr, p.stderr
    with h5py.File(changed, "r+") as f:  # an edit that follows formats/SCHEMA.md updates the digest
        set_digest(f, "0_0_0")
    p = run([steadymap, "diff", "--json", archive, changed], 1)
    total = json.loads(p.stdout)["total"]
    assert total["common_changed"] == 1 and total["became_free"] == 1, total
    incomparable = os.path.join(work, "incomparable.h5")
    shutil.copy(archive, incomparable)
    with h5py.File(incomparable, "r+") as f:
        f["parameters"].attrs["voxel_size"] = np.array([0.5])
    p = run([steadymap, "diff", archive, incomparable], 2)
    assert "not comparable" in p.stderr and "voxel size" in p.stderr, p.stderr
    run([steadymap, "diff", archive, os.path.join(work, "missing.h5")], 2)
    print("diff: exit codes 0 / 1 / 2 as documented")


def check_render(steadymap, work, archive):
    png = os.path.join(work, "map.png")
    p = run([steadymap, "render", archive, "-o", png, "--resolution", "2"], 0)
    with open(png, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", head[:8]
    width, height = struct.unpack(">II", head[16:24])
    assert f"{width} x {height} px" in p.stdout, (p.stdout, width, height)
    run([steadymap, "render", archive, "-o", png, "--color", "sideways"], 2)
    print(f"render: {width} x {height}")


def check_inspect(steadymap, archive):
    p = run([steadymap, "inspect", "--json", archive], 0)
    j = json.loads(p.stdout)
    assert sum(j["total"]["occupancy_histogram"]) == j["total_cells"], j["total"]
    assert all(s["storage_bytes"] > 0 for s in j["submaps"])
    assert j["total"]["storage_bytes"] == sum(s["storage_bytes"] for s in j["submaps"])


def main():
    steadymap, writer, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    subprocess.run([writer, work], check=True, capture_output=True)
    archive = os.path.join(work, "sample.h5")
    check_beluga(steadymap, work, archive)
    check_diff(steadymap, work, archive)
    check_render(steadymap, work, archive)
    check_inspect(steadymap, archive)
    print("ok")


if __name__ == "__main__":
    main()
