"""Issue 19 item 1: a KITTI-layout sequence and a PCD folder go through build -> localize -> evaluate
from the CLI. Both are written from the first scans of a simulated RobotCar traversal: the KITTI
sequence as velodyne/*.bin (x y z intensity, z up), times.txt, calib.txt (Tr) and poses.txt; the
PCD folder as binary PCD scans whose VIEWPOINT holds the pose. Neither has odometry: localize derives
it from the poses with its noise model."""
import json
import math
import os
import struct
import sys

from e2e_util import arguments, run

SCANS = 60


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


def write_layouts(traversal, work):
    stamps = [int(line.split()[0]) for line in open(os.path.join(traversal, "velodyne_left.timestamps"))][:SCANS]
    truth = read_truth(os.path.join(traversal, "truth", "poses_velodyne.tum"))
    kitti, pcd = os.path.join(work, "kitti", "sequences", "00"), os.path.join(work, "pcdseq", "pcd")
    os.makedirs(os.path.join(kitti, "velodyne"))
    os.makedirs(pcd)
    times, poses = [], []
    for k, stamp in enumerate(stamps):
        points = [(x, -y, -z, i) for x, y, z, i in read_robotcar_bin(os.path.join(traversal, "velodyne_left", f"{stamp}.bin"))]
        R, t = z_up(*interpolate(truth, stamp + 25000))  # mid-sweep: one pose per scan
        times.append(f"{(stamp + 25000 - stamps[0]) * 1e-6:.6f}")
        # Tr = identity: the camera frame is the lidar's, P = T_world_lidar
        poses.append(" ".join(f"{v:.9g}" for row in range(3) for v in R[row] + [t[row]]))
        body = b"".join(struct.pack("<4f", *p) for p in points)
        open(os.path.join(kitti, "velodyne", f"{k:06d}.bin"), "wb").write(body)
        w, x, y, z = matrix_quaternion(R)
        header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                  f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT {t[0]:.9g} {t[1]:.9g} {t[2]:.9g} {w:.9g} {x:.9g} {y:.9g} {z:.9g}\n"
                  f"POINTS {len(points)}\nDATA binary\n")
        open(os.path.join(pcd, f"{k:06d}.pcd"), "wb").write(header.encode() + body)
    open(os.path.join(kitti, "times.txt"), "w").write("\n".join(times) + "\n")
    open(os.path.join(kitti, "poses.txt"), "w").write("\n".join(poses) + "\n")
    open(os.path.join(kitti, "calib.txt"), "w").write("Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n")
    return kitti, os.path.dirname(pcd)


def through_the_cli(opts, name, seq, fmt):
    exe, work = opts.steadymap, opts.work
    out = lambda f: os.path.join(work, f"{name}_{f}")
    build = run([exe, "build", "--traversal", seq, "-o", out("map.h5"), "--quiet"])
    assert "scans 60 " in build, f"{name}: build used every scan:\n{build}"
    ref = run([exe, "align-gt", "--traversal", seq, "--format", fmt, "-o", out("gt.tum")])
    assert "sensor poses    60" in ref, f"{name}: align-gt wrote the source's poses:\n{ref}"
    loc = run([exe, "localize", "--map", out("map.h5"), "--traversal", seq, "--method", "baseline", "--init", "gaussian",
               "--reference", out("gt.tum"), "--particles", "200", "-o", out("est.tum"), "--quiet"])
    assert "odometry from the poses with noise" in loc or "reference" in loc, f"{name}: localize ran:\n{loc}"
    ev = json.loads(run([exe, "evaluate", "--estimate", out("est.tum"), "--reference", out("gt.tum"), "--json"]))
    print(f"{name}: ATE RMSE {ev['ate_rmse']:.3f} m over {ev.get('associated', '?')} poses")
    assert ev["ate_rmse"] < 0.5, f"{name}: ATE RMSE {ev['ate_rmse']:.3f} m, expected < 0.5 m in the map of its own scans"
    # the label-free static map of the same sequence (auto labels)
    stat = run([exe, "build", "--traversal", seq, "--map-type", "static", "-o", out("static.h5"), "--quiet"])
    assert "δm = S" in stat, f"{name}: a static map from auto labels:\n{stat}"


def main():
    opts = arguments()
    traversal = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data) if os.path.isdir(os.path.join(opts.data, d)))[0]
    kitti, pcd = write_layouts(traversal, opts.work)
    through_the_cli(opts, "kitti", kitti, "kitti")
    through_the_cli(opts, "pcd", pcd, "pcd")
    # partition-score needs the simulator's truth: a KITTI sequence is refused, naming it
    import subprocess
    p = subprocess.run([opts.steadymap, "partition-score", "--traversal", kitti], capture_output=True, text=True)
    assert p.returncode == 2 and "needs the simulator's truth" in p.stderr and kitti in p.stderr, f"partition-score on KITTI: {p.returncode} {p.stderr}"
    return 0


if __name__ == "__main__":
    sys.exit(main())
