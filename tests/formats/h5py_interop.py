#!/usr/bin/python3
"""Reads an archive written by steadymap with plain h5py, following formats/SCHEMA.md only: format 2
layout (true scalars, fixed-length strings, every dataset chunked with Fletcher-32 and described by
`units` and `description`), the submap digests recomputed with a Python FNV-1a, and every cell's
mean and covariance recomputed from the raw points the writer used."""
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


def fnv1a64(data, h=0xCBF29CE484222325):
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def fixed_length(dtype):
    info = h5py.check_string_dtype(dtype)
    return info is not None and info.length is not None


def check_layout(f):
    """True scalars, fixed-length strings, Fletcher-32 and units/description on every dataset."""
    params = f["parameters"].attrs
    for name in ["voxel_size", "gaussian_min_points", "gaussian_min_eigen_ratio", "occupancy_clamp"]:
        assert params.get_id(name).shape == (), (name, params.get_id(name).shape)
        assert np.isscalar(params[name]) and isinstance(params[name], np.generic), (name, type(params[name]))
    assert isinstance(params["gaussian_min_points"], np.integer)
    assert float(params["voxel_size"]) == 0.6  # float() of a true scalar: no numpy deprecation warning
    for obj, name in [(f, "format"), (f, "writer_version"), (f["parameters"], "map_classes"), (f["frame"], "utm_zone")]:
        assert fixed_length(obj.attrs.get_id(name).dtype), (name, obj.attrs.get_id(name).dtype)
    assert fixed_length(f["sources/name"].dtype), f["sources/name"].dtype
    datasets = []
    f.visititems(lambda name, obj: datasets.append((name, obj)) if isinstance(obj, h5py.Dataset) else None)
    for name, ds in datasets:
        assert ds.fletcher32 and ds.chunks is not None, name
        assert "units" in ds.attrs and "description" in ds.attrs, name
        assert fixed_length(ds.attrs.get_id("units").dtype), name
    return len(datasets)


failures = 0
with h5py.File(os.path.join(work, "sample.h5"), "r") as f:
    fmt = f.attrs["format"]
    fmt = fmt.decode() if isinstance(fmt, bytes) else fmt
    assert fmt == "steadymap-ndtom", fmt
    assert list(f.attrs["format_version"]) == [2, 1], f.attrs["format_version"]
    n_datasets = check_layout(f)
    voxel = float(f["parameters"].attrs["voxel_size"])
    min_points = int(f["parameters"].attrs["gaussian_min_points"])
    size = f["parameters"].attrs["submap_size"]
    origin = f["parameters"].attrs["submap_origin"]
    assert abs(voxel - 0.6) < 1e-12
    names = [s.decode() for s in f["sources/name"][...]]
    assert names[0] == "2019-01-10-11-46-21-radar-oxford-10k", names
    index_keys, counts, digests = f["index/tile_key"][...], f["index/cell_count"][...], f["index/digest"][...]
    checked = with_covariance = 0
    for tile, count, digest in zip(index_keys, counts, digests):
        name = "%d_%d_%d" % tuple(tile)
        g = f["submaps"][name]
        columns = [g[c][...] for c in ["cell_key", "n", "mean_offset", "scatter", "log_odds", "class_points"]]
        assert fnv1a64(b"".join(c.astype(c.dtype.newbyteorder("<")).tobytes() for c in columns)) == digest, name
        keys, n, mean, scatter = columns[0], columns[1].astype(np.float64), columns[2], columns[3]
        assert keys.shape == (count, 3) and mean.shape == (count, 3) and scatter.shape == (count, 6)
        assert g["mean_offset"].shuffle and g["mean_offset"].compression == "gzip"
        lo = origin + tile * size
        for i in range(count):
            centre = (keys[i] + 0.5) * voxel
            assert np.all(centre >= lo) and np.all(centre < lo + size), "cell outside its submap bounds"
            raw = np.array(points[(name, *keys[i])])
            assert len(raw) == n[i], (name, keys[i], len(raw), n[i])
            if np.abs(centre + mean[i] - raw.mean(axis=0)).max() > 1e-6:
                failures += 1
            checked += 1
            if n[i] < min_points:  # SCHEMA.md: no Gaussian (and n - 1 may be 0)
                continue
            xx, xy, xz, yy, yz, zz = scatter[i]
            cov = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]], dtype=np.float64) / (n[i] - 1)
            if np.abs(cov - np.cov(raw.T)).max() > 1e-5:
                failures += 1
            with_covariance += 1
print("h5py: %d datasets laid out as format 2; recomputed %d digests, %d cells (%d covariances), %d mismatches"
      % (n_datasets, len(digests), checked, with_covariance, failures))
sys.exit(1 if failures or checked < 200 or with_covariance < 100 else 0)
