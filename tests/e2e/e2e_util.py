"""What the end-to-end scripts share: their arguments and a fresh work folder, running a command that
must succeed, a check that fails the test with its message, and the first scans of a simulated
traversal written as a KITTI sequence and as a PCD folder (write_layouts)."""
import argparse
import math
import os
import shutil
import struct
import subprocess


def arguments(*extra):
    """--steadymap BIN --data TINY_DATA --work DIR (and each of `extra`, e.g. "--source"), all
    required; the work folder is emptied."""
    ap = argparse.ArgumentParser()
    for name in ("--steadymap", "--data", "--work") + extra:
        ap.add_argument(name, required=True)
    opts = ap.parse_args()
    shutil.rmtree(opts.work, ignore_errors=True)
    os.makedirs(opts.work)
    return opts


def run(argv):
    """Runs argv; its standard output. A non-zero exit fails the test with both outputs."""
    proc = subprocess.run(argv, capture_output=True, text=True, errors="replace")
    assert proc.returncode == 0, f"failed ({proc.returncode}): {' '.join(argv)}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def check(cond, message):
    assert cond, "FAIL: " + message


def quaternion_matrix(qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def z_up(R, t):
    """F . T . F with F = diag(1, -1, -1): the project's z-down pose as a z-up one."""
    f = [1, -1, -1]
    return [[f[i] * R[i][j] * f[j] for j in range(3)] for i in range(3)], [f[i] * t[i] for i in range(3)]


def matrix_quaternion(R):
    w = math.sqrt(max(0.0, 1 + R[0][0] + R[1][1] + R[2][2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0][0] - R[1][1] - R[2][2])) / 2, R[2][1] - R[1][2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0][0] + R[1][1] - R[2][2])) / 2, R[0][2] - R[2][0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0][0] - R[1][1] + R[2][2])) / 2, R[1][0] - R[0][1])
    return w, x, y, z


def interpolate(truth, stamp):
    """Linear position, nearest rotation (the scans are 50 ms apart, the truth finer)."""
    for a, b in zip(truth, truth[1:]):
        if a[0] <= stamp <= b[0]:
            f = (stamp - a[0]) / max(1, b[0] - a[0])
            t = [a[1][i] + f * (b[1][i] - a[1][i]) for i in range(3)]
            return (a if f < 0.5 else b)[2], t
    raise AssertionError(f"stamp {stamp} outside the truth poses")


def read_truth(path):
    out = []
    for line in open(path):
        v = line.split()
        sec, _, frac = v[0].partition(".")
        stamp = int(sec) * 1000000 + int((frac + "000000")[:6])
        out.append((stamp, [float(x) for x in v[1:4]], quaternion_matrix(*[float(x) for x in v[4:8]])))
    return out


def read_robotcar_bin(path):
    """Planar float32 4xN: x..., y..., z..., intensity... (sensor frame, z down)."""
    data = open(path, "rb").read()
    n = len(data) // 16
    v = struct.unpack(f"<{4 * n}f", data)
    return [(v[i], v[n + i], v[2 * n + i], v[3 * n + i]) for i in range(n)]


def tum_line(stamp_us, R, t):
    """stamp x y z qx qy qz qw (stamp in s)."""
    w, x, y, z = matrix_quaternion(R)
    return f"{stamp_us // 1000000}.{stamp_us % 1000000:06d} " + " ".join(f"{v:.9g}" for v in t + [x, y, z, w])


def write_layouts(traversal, scans, kitti=None, pcd=None, pcd_poses=None, pcd_odometry=None):
    """The first `scans` scans of a simulated RobotCar traversal, each placed with its truth pose at
    mid-sweep (one pose per scan), turned z up (x forward, y left):
      kitti: a KITTI sequence folder: velodyne/*.bin (x y z intensity), times.txt, calib.txt
             (Tr = identity: the camera frame is the lidar's) and poses.txt (P = T_world_lidar);
      pcd:   a folder of binary PCD scans (x y z intensity) whose VIEWPOINT holds the pose, or, with
             pcd_poses, the identity, the poses going to that TUM file (z up, the scans' stamps);
      pcd_odometry: a TUM file of the same poses in the project's z-down frames (localize --odometry).
    Every folder and file given is written; the worlds of all of them are the simulation's."""
    stamps = [int(line.split()[0]) for line in open(os.path.join(traversal, "velodyne_left.timestamps"))][:scans]
    truth = read_truth(os.path.join(traversal, "truth", "poses_velodyne.tum"))
    for folder in (os.path.join(kitti, "velodyne") if kitti else None, pcd):
        if folder:
            os.makedirs(folder)
    times, poses, tum_poses, tum_odometry = [], [], [], []
    for k, stamp in enumerate(stamps):
        points = [(x, -y, -z, i) for x, y, z, i in read_robotcar_bin(os.path.join(traversal, "velodyne_left", f"{stamp}.bin"))]
        R_down, t_down = interpolate(truth, stamp + 25000)  # mid-sweep: one pose per scan
        R, t = z_up(R_down, t_down)
        times.append(f"{(stamp + 25000 - stamps[0]) * 1e-6:.6f}")
        # Tr = identity: the camera frame is the lidar's, P = T_world_lidar
        poses.append(" ".join(f"{v:.9g}" for row in range(3) for v in R[row] + [t[row]]))
        tum_poses.append(tum_line(stamp + 25000, R, t))
        tum_odometry.append(tum_line(stamp + 25000, R_down, t_down))
        body = b"".join(struct.pack("<4f", *p) for p in points)
        if kitti:
            open(os.path.join(kitti, "velodyne", f"{k:06d}.bin"), "wb").write(body)
        if pcd:
            w, x, y, z = matrix_quaternion(R)
            viewpoint = "0 0 0 1 0 0 0" if pcd_poses else f"{t[0]:.9g} {t[1]:.9g} {t[2]:.9g} {w:.9g} {x:.9g} {y:.9g} {z:.9g}"
            header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                      f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT {viewpoint}\nPOINTS {len(points)}\nDATA binary\n")
            open(os.path.join(pcd, f"{k:06d}.pcd"), "wb").write(header.encode() + body)
    if kitti:
        open(os.path.join(kitti, "times.txt"), "w").write("\n".join(times) + "\n")
        open(os.path.join(kitti, "poses.txt"), "w").write("\n".join(poses) + "\n")
        open(os.path.join(kitti, "calib.txt"), "w").write("Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n")
    for path, lines in ((pcd_poses, tum_poses), (pcd_odometry, tum_odometry)):
        if path:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            open(path, "w").write("\n".join(lines) + "\n")
