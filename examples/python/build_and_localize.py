"""Build a map from numpy points and localise in it, with the installed `steadymap` module.

    PYTHONPATH=<prefix>/lib/python3.X/dist-packages /usr/bin/python3 build_and_localize.py [MAP.h5]

With MAP.h5 it also writes the map and reads it back. Frames: the map's world frame is FRD (x forward,
y right, z down); cells(frame="flu") gives REP-103 arrays (z up).
"""
import sys

import numpy as np

import steadymap

# A wall at x = 10 m and one at y = 10 m, 3 m high (z down: from z = 0 to z = -3).
y, z = np.meshgrid(np.arange(-10, 10, 0.05), np.arange(0, -3, -0.05))
wall_a = np.stack([np.full(y.size, 10.0), y.ravel(), z.ravel()], axis=1)
x, z = np.meshgrid(np.arange(0, 10, 0.05), np.arange(0, -3, -0.05))
wall_b = np.stack([x.ravel(), np.full(x.size, 10.0), z.ravel()], axis=1)
walls_world = np.concatenate([wall_a, wall_b])


def pose(x, y, z=-1.0):
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


builder = steadymap.MapBuilder()
for x0 in (0.0, 1.0, 2.0):
    T = pose(x0, 0.0)
    builder.insert(T, walls_world - T[:3, 3])  # the points in the sensor frame
world_map = builder.finish()
if len(sys.argv) > 1:
    world_map.write(sys.argv[1])
    world_map = steadymap.Map.load(sys.argv[1])
cells = world_map.cells(frame="flu")
print(f"{world_map.total_cells} cells; occupied {np.count_nonzero(cells['log_odds'] > 0)}; "
      f"highest mean z (flu, up) {cells['means'][:, 2].max():.2f} m")

mcl = steadymap.NdtMcl({"num_particles": 200}, world_map)
mcl.initialize_gaussian(pose(2.4, 2.7), sigma_xy=0.5, sigma_yaw=0.05)
scan = (walls_world - [2.0, 3.0, -1.0]).astype(np.float32)  # seen from (2, 3)
for _ in range(10):
    mcl.predict(np.eye(4))
    r = mcl.update(scan)
print(f"{r['status']}: x {r['x']:.3f} y {r['y']:.3f} yaw {r['yaw']:.4f} ({r['message']})")
