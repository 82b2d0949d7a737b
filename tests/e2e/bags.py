"""ROS 2 bags through the CLI. A simulated RobotCar traversal written as MCAP (`export-bag`, zstd,
lz4 and uncompressed chunks) and read back (`--format mcap`) gives the same map, cell for cell, as
the RobotCar-format traversal (`diff` exit 0), and the same localisation for the same seed (the same
TUM bytes); align-gt of the bag writes the bag's own poses. Broken bags (truncated, a chunk with a
wrong CRC, an unknown compression, a missing topic, a tf tree without the lidar frame) exit 2 with
one line naming the file and the record, and write nothing."""
import os
import subprocess

from e2e_util import arguments, run, write_layouts

SCANS = "40"
BAG = ["--format", "mcap", "--poses-topic", "/ground_truth", "--odometry-topic", "/odom"]


def refused(exe, argv, output, *expected):
    p = subprocess.run([exe] + argv, capture_output=True, text=True, errors="replace")
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert p.returncode == 2, f"{argv}: exit {p.returncode}, expected 2\n{p.stdout}{p.stderr}"
    assert len(lines) == 1, f"{argv}: expected one line, found {lines}"
    for e in expected:
        assert e in lines[0], f"{argv}: expected {e!r} in {lines[0]!r}"
    assert not os.path.exists(output), f"{argv}: wrote {output}"


def main():
    opts = arguments()
    exe, work = opts.steadymap, opts.work
    out = lambda f: os.path.join(work, f)
    traversal = sorted(os.path.join(opts.data, d) for d in os.listdir(opts.data) if os.path.isdir(os.path.join(opts.data, d)))[0]
    common = ["--poses", "truth", "--labels", "auto", "--max-scans", SCANS, "--quiet"]
    run([exe, "build", "--traversal", traversal, "-o", out("robotcar.h5")] + common)
    run([exe, "localize", "--map", out("robotcar.h5"), "--traversal", traversal, "--method", "baseline", "--max-scans", SCANS,
         "--seed", "3", "-o", out("robotcar.tum"), "--quiet"])
    for compression in ("zstd", "lz4", "none"):
        bag = out(f"{compression}.mcap")
        run([exe, "export-bag", "--traversal", traversal, "--poses", "truth", "--compression", compression, "-o", bag])
        run([exe, "build", "--traversal", bag, "-o", out(f"{compression}.h5")] + BAG + common[2:])
        d = subprocess.run([exe, "diff", out("robotcar.h5"), out(f"{compression}.h5")], capture_output=True, text=True)
        assert d.returncode == 0 and "maps are identical" in d.stdout, f"{compression}: diff exit {d.returncode}\n{d.stdout}{d.stderr}"
        run([exe, "localize", "--map", out("robotcar.h5"), "--traversal", bag, "--method", "baseline", "--max-scans", SCANS, "--seed", "3",
             "-o", out(f"{compression}.tum"), "--quiet"] + BAG)
        same = open(out("robotcar.tum"), "rb").read() == open(out(f"{compression}.tum"), "rb").read()
        assert same, f"{compression}: the localisation of the bag differs from the traversal's"
        print(f"{compression}: {os.path.getsize(bag)} bytes, same map, same estimates")
    gt = run([exe, "align-gt", "--traversal", out("zstd.mcap")] + BAG + ["-o", out("bag_gt.tum")])
    assert "velodyne_left poses" in gt and "nav_msgs/Odometry /ground_truth" in gt, gt

    # Broken bags: exit 2, one line naming the record, nothing written.
    good = open(out("none.mcap"), "rb").read()
    with open(out("cut.mcap"), "wb") as f:
        f.write(good[: len(good) // 2])
    at = good.index(b"velodyne_left", len(good) // 2)
    with open(out("crc.mcap"), "wb") as f:
        f.write(good[:at] + b"V" + good[at + 1:])
    with open(out("zzzz.mcap"), "wb") as f:
        f.write(open(out("zstd.mcap"), "rb").read().replace(b"zstd", b"zzzz"))
    cloud = lambda bag, *extra: ["cloud", "--traversal", bag, "--format", "mcap", "--poses-topic", "/ground_truth"] + list(extra) + ["-o", out("c.ply")]
    refused(exe, cloud(out("cut.mcap")), out("c.ply"), "cut.mcap", "truncated")
    refused(exe, cloud(out("crc.mcap")), out("c.ply"), "crc.mcap", "chunk at byte", "CRC-32")
    refused(exe, cloud(out("zzzz.mcap")), out("c.ply"), "zzzz.mcap", "chunk at byte", "found 'zzzz'")
    refused(exe, cloud(out("zstd.mcap"), "--topic", "/velodyne_points"), out("c.ply"), "--topic /velodyne_points", "/points (sensor_msgs/msg/PointCloud2")
    refused(exe, ["build", "--traversal", out("zstd.mcap"), "--format", "mcap", "-o", out("m.h5")], out("m.h5"), "--poses-topic", "found 2")
    # a fixed frame the tree does not have; a bag of a KITTI sequence has no odometry and no /tf:
    # its tf tree lacks the lidar frame
    refused(exe, ["align-gt", "--traversal", out("zstd.mcap"), "--format", "mcap", "--poses-topic", "tf", "--bag-frame", "world", "-o", out("x.tum")],
            out("x.tum"), "--bag-frame world", "expected the parent")
    kitti = out("kitti/sequences/00")
    write_layouts(traversal, 20, kitti=kitti)
    run([exe, "export-bag", "--traversal", kitti, "-o", out("kitti.mcap")])
    refused(exe, ["align-gt", "--traversal", out("kitti.mcap"), "--format", "mcap", "--poses-topic", "tf", "-o", out("x.tum")],
            out("x.tum"), "kitti.mcap", "expected the lidar frame 'sensor'", "/tf holds none")

if __name__ == "__main__":
    main()
