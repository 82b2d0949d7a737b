#!/usr/bin/python3
"""Reads an archive written by steadymap with plain h5py, following formats/SCHEMA.md only, and
recomputes every cell's mean and covariance from the raw points the writer used."""
import collections
import os
import subprocess
import sys

import h5py
import numpy as np

writer, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
subprocess.run([writer, work], check=True)

points = collections.defaultdict(list)
for line in open(os.path.join(work, "sample_points.txt")):
    sub, kx, ky, kz, x, y, z = line.split()
    points[(sub, int(kx), int(ky), int(kz))].append((float(x), float(y), float(z)))

failures = 0
with h5py.File(os.path.join(work, "sample.h5"), "r") as f:
    assert f.attrs["format"].decode() if isinstance(f.attrs["format"], bytes) else f.attrs["format"] == "steadymap-ndtom"
    assert list(f.attrs["format_version"]) == [1, 0], f.attrs["format_version"]
    voxel = float(f["parameters"].attrs["voxel_size"])
    size = f["parameters"].attrs["submap_size"]
    origin = f["parameters"].attrs["submap_origin"]
    assert abs(voxel - 0.6) < 1e-12
    index_keys = f["index/tile_key"][...]
    counts = f["index/cell_count"][...]
    checked = 0
    for tile, count in zip(index_keys, counts):
        name = "%d_%d_%d" % tuple(tile)
        g = f["submaps"][name]
        keys, n, mean, scatter = g["cell_key"][...], g["n"][...], g["mean_offset"][...], g["scatter"][...]
        assert keys.shape == (count, 3) and mean.shape == (count, 3) and scatter.shape == (count, 6)
        assert g["mean_offset"].fletcher32 and g["mean_offset"].shuffle and g["mean_offset"].compression == "gzip"
        lo = origin + tile * size
        for i in range(count):
            centre = (keys[i] + 0.5) * voxel
            assert np.all(centre >= lo) and np.all(centre < lo + size), "cell outside its submap bounds"
            raw = np.array(points[(name, *keys[i])])
            assert len(raw) == n[i], (name, keys[i], len(raw), n[i])
            xx, xy, xz, yy, yz, zz = scatter[i]
            cov = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=np.float64) / (n[i] - 1)
            if np.abs(centre + mean[i] - raw.mean(axis=0)).max() > 1e-6:
                failures += 1
            if np.abs(cov - np.cov(raw.T)).max() > 1e-5:
                failures += 1
            checked += 1
print("h5py recomputed %d cells, %d mismatches" % (checked, failures))
sys.exit(1 if failures or checked < 200 else 0)
