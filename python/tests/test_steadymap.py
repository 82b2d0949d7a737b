"""Tests of the installed Python module `steadymap` (run by ctest with Debian's /usr/bin/python3).

Environment: PYTHONPATH holds the installed module, STEADYMAP_CLI the steadymap executable.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import steadymap


def walls_world():
    """Two perpendicular walls, 3 m high (world frame FRD: z down, so z from 0 to -3 m)."""
    i, j = np.meshgrid(np.arange(400), np.arange(60), indexing="ij")
    a = np.stack([10.0 + 0.01 * ((i + j) % 3), -10.0 + 0.05 * i + 0.025, -0.025 - 0.05 * j], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(200), np.arange(60), indexing="ij")
    b = np.stack([0.025 + 0.05 * i, 10.0 + 0.01 * ((i + j) % 3), -0.025 - 0.05 * j], axis=-1).reshape(-1, 3)
    return np.concatenate([a, b])


def pose(x, y, z, yaw=0.0):
    T = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    T[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
    T[:3, 3] = [x, y, z]
    return T


def in_sensor(T_world_sensor, points_world):
    T = np.linalg.inv(T_world_sensor)
    return points_world @ T[:3, :3].T + T[:3, 3]


def build_map():
    builder = steadymap.MapBuilder({"voxel_size": 0.6})
    points = walls_world()
    for k, x in enumerate([0.0, 1.0, 2.0]):
        T = pose(x, 0.0, -1.0)
        classes = np.full(len(points), k % 2, dtype=np.uint8)  # S for the 1st and 3rd scan, E for the 2nd
        builder.insert(T, in_sensor(T, points), classes)
    return builder.finish()


class ArchiveArrays(unittest.TestCase):
    """The archive's arrays say what `steadymap inspect --json` says."""

    def test_arrays_equal_inspect_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "map.h5")
            build_map().write(path)
            archive = steadymap.open_archive(path)
            report = json.loads(subprocess.run([os.environ["STEADYMAP_CLI"], "inspect", "--json", path],
                                               check=True, capture_output=True, text=True).stdout)
        meta = archive.metadata
        self.assertEqual(meta["voxel_size"], report["voxel_size"])
        self.assertEqual(meta["submap_size"], report["submap_size"])
        self.assertEqual(meta["map_classes"], report["map_classes"])
        self.assertEqual(archive.total_cells, report["total_cells"])
        self.assertEqual([list(s["key"]) for s in archive.submaps], [s["key"] for s in report["submaps"]])
        self.assertEqual([s["cell_count"] for s in archive.submaps], [s["cells"] for s in report["submaps"]])
        cells = archive.cells()
        total = report["total"]
        self.assertEqual(len(cells["n"]), total["cells"])
        self.assertEqual(int(np.count_nonzero(cells["n"] > 0)), total["cells_with_points"])
        self.assertEqual(int(np.count_nonzero(cells["log_odds"] > 0)), total["occupied_cells"])
        self.assertEqual(cells["class_points"].sum(axis=0).tolist(), total["class_points"])
        self.assertGreater(total["class_points"][0], 0)
        self.assertGreater(total["class_points"][1], 0)
        for submap, entry in zip(archive.submaps, report["submaps"]):
            part = archive.cells(submap=submap["key"])
            self.assertEqual(part["class_points"].sum(axis=0).tolist(), entry["class_points"])
        # Shapes and the derived columns.
        n = len(cells["n"])
        self.assertEqual(cells["keys"].shape, (n, 3))
        self.assertEqual(cells["covariances"].shape, (n, 3, 3))
        centre = (cells["keys"] + 0.5) * meta["voxel_size"]
        np.testing.assert_allclose(cells["means"], centre + cells["mean_offset"], atol=1e-6)
        # Every wall point lies within 0.03 m of x = 10 or y = 10: so do the means of the cells of
        # one wall (those at the corner mix both walls).
        occupied = cells["means"][cells["n"] >= 5]
        dist = np.minimum(np.abs(occupied[:, 0] - 10.0), np.abs(occupied[:, 1] - 10.0))
        self.assertLess(np.percentile(dist, 95), 0.03)


class Frames(unittest.TestCase):
    def test_flu_is_frd_turned_about_x(self):
        m = build_map()
        frd, flu = m.cells(frame="frd"), m.cells(frame="flu")
        np.testing.assert_array_equal(flu["keys"][:, 0], frd["keys"][:, 0])
        np.testing.assert_array_equal(flu["keys"][:, 1:], -frd["keys"][:, 1:] - 1)
        np.testing.assert_allclose(flu["means"], frd["means"] * [1, -1, -1], atol=1e-9)
        np.testing.assert_array_equal(flu["log_odds"], frd["log_odds"])
        # The walls stand on z = 0 and reach up: z up in flu.
        self.assertGreater(flu["means"][:, 2].max(), 2.0)
        self.assertLess(frd["means"][:, 2].min(), -2.0)
        with self.assertRaises(ValueError):
            m.cells(frame="enu")


class BelugaExport(unittest.TestCase):
    """`export --format beluga --frame flu` read back with h5py: z up, the ground below the sensor."""

    def test_flu_has_z_up(self):
        import h5py
        sensor_frd = np.array([0.0, 0.0, -1.5])  # 1.5 m above the ground (z down)
        x, y = np.meshgrid(np.arange(-5, 5, 0.05), np.arange(-5, 5, 0.05))
        ground_world = np.stack([x.ravel(), y.ravel(), 0.01 * ((x.ravel() * 20).astype(int) % 3)], axis=1)
        builder = steadymap.MapBuilder()
        T = pose(*sensor_frd)
        builder.insert(T, in_sensor(T, ground_world))
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ground.h5")
            builder.write(path)
            means = {}
            for frame in ("frd", "flu"):
                out = os.path.join(tmp, f"beluga_{frame}.h5")
                subprocess.run([os.environ["STEADYMAP_CLI"], "export", path, "--format", "beluga", "--frame", frame, "-o", out],
                               check=True, capture_output=True)
                with h5py.File(out, "r") as f:
                    means[frame] = f["means"][()]
                    cells = f["cells"][()]
                    self.assertEqual(cells.shape, means[frame].shape)
                    # beluga's cell convention: floor(mean / resolution)
                    np.testing.assert_array_equal(cells, np.floor(means[frame] / f["resolution"][()]).astype(np.int32))
        self.assertGreater(len(means["flu"]), 100)
        sensor_flu = sensor_frd * [1, -1, -1]
        self.assertTrue(np.all(means["flu"][:, 2] < sensor_flu[2] - 1.0), "flu: the ground lies below the sensor")
        self.assertTrue(np.all(means["frd"][:, 2] > sensor_frd[2] + 1.0), "frd: the ground lies at larger z (z down)")
        np.testing.assert_allclose(np.sort(means["flu"][:, 2]), np.sort(-means["frd"][:, 2]), atol=1e-9)


class Localisation(unittest.TestCase):
    """A map built from numpy points localises a synthetic scan within 0.2 m (bound stated here)."""

    def test_localises_within_bound(self):
        m = build_map()
        mcl = steadymap.NdtMcl({"num_particles": 200, "seed": 7}, m)
        del m  # the filter keeps its map
        self.assertEqual(mcl.status, "uninitialized")
        truth = pose(2.0, 3.0, -1.0)
        mcl.initialize_gaussian(pose(2.4, 2.7, -1.0), sigma_xy=0.5, sigma_yaw=0.05)
        scan = in_sensor(truth, walls_world()).astype(np.float32)
        for _ in range(10):
            mcl.predict(np.eye(4))
            r = mcl.update(scan)
        self.assertIn(r["status"], ("initializing", "tracking"))
        self.assertIsInstance(mcl.message, str)
        self.assertLess(math.hypot(r["x"] - 2.0, r["y"] - 3.0), 0.2)
        self.assertEqual(r["T_world_vehicle"].shape, (4, 4))

    def test_bad_config_names_the_key(self):
        with self.assertRaisesRegex(ValueError, "no_such_key"):
            steadymap.NdtMcl({"no_such_key": 1}, build_map())


if __name__ == "__main__":
    unittest.main(verbosity=2)
