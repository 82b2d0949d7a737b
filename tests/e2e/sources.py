"""A KITTI-layout sequence and a PCD folder go through build -> localize -> evaluate
from the CLI. Both are written from the first scans of a simulated RobotCar traversal: the KITTI
sequence as velodyne/*.bin (x y z intensity, z up), times.txt, calib.txt (Tr) and poses.txt; the
PCD folder as binary PCD scans whose VIEWPOINT holds the pose. Neither has odometry: localize derives
it from the poses with its noise model."""
import json
import os
import sys

from e2e_util import arguments, run, write_layouts

SCANS = 60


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
    kitti, pcd = os.path.join(opts.work, "kitti", "sequences", "00"), os.path.join(opts.work, "pcdseq")
    write_layouts(traversal, SCANS, kitti=kitti, pcd=os.path.join(pcd, "pcd"))
    through_the_cli(opts, "kitti", kitti, "kitti")
    through_the_cli(opts, "pcd", pcd, "pcd")
    # partition-score needs the simulator's truth: a KITTI sequence is refused, naming it
    import subprocess
    p = subprocess.run([opts.steadymap, "partition-score", "--traversal", kitti], capture_output=True, text=True)
    assert p.returncode == 2 and "needs the simulator's truth" in p.stderr and kitti in p.stderr, f"partition-score on KITTI: {p.returncode} {p.stderr}"
    return 0


if __name__ == "__main__":
    sys.exit(main())
