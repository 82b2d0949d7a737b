// Traversal folders and point clouds: a tiny synthetic traversal written with the library's
// writers (the simulator's path), and clouds of the real sample.
#include "steadymap/converters/traversal.h"

#include <cstring>

#include "converters_test_util.h"
#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/point_cloud.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/timestamps.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;
constexpr Timestamp kT0 = 1547131046710002;

VelodyneRaw small_raw(std::size_t columns, Timestamp t0) {
  VelodyneRaw raw;
  raw.resize(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    for (int k = 0; k < 32; ++k) {
      raw.range[k * columns + c] = static_cast<std::uint16_t>(1000 + 50 * k + c);
      raw.intensity[k * columns + c] = static_cast<std::uint8_t>(k + c);
    }
    raw.azimuth[c] = static_cast<std::uint16_t>(c * 1000);
    raw.column_stamps_us[c] = t0 + 50 * static_cast<Timestamp>(c);
  }
  return raw;
}

/// velodyne_left with scan 0 as .bin, scan 1 as .png, scan 2 as both (different contents);
/// gt/radar_odometry.csv driving 1 m per 50 ms along x; gps/ins.csv level, heading north.
fs::path write_traversal(const std::string& name) {
  const fs::path dir = test::scratch_dir("converters_" + name) / "2019-01-10-14-36-48-radar-oxford-10k";
  fs::create_directories(dir / "velodyne_left");
  fs::create_directories(dir / "velodyne_left_labels");
  fs::create_directories(dir / "gt");
  fs::create_directories(dir / "gps");
  const std::vector<FrameStamp> frames = {{kT0, 1}, {kT0 + 50000, 1}, {kT0 + 100000, 1}};
  write_timestamps((dir / "velodyne_left.timestamps").string(), frames);
  VelodyneScan bin0 = hdl32_scan_from_raw(small_raw(6, kT0));
  write_velodyne_bin((dir / "velodyne_left" / (std::to_string(kT0) + ".bin")).string(), bin0);
  write_velodyne_raw_png((dir / "velodyne_left" / (std::to_string(kT0 + 50000) + ".png")).string(),
                         small_raw(5, kT0 + 50000));
  write_velodyne_bin((dir / "velodyne_left" / (std::to_string(kT0 + 100000) + ".bin")).string(),
                     hdl32_scan_from_raw(small_raw(4, 0)));
  write_velodyne_raw_png((dir / "velodyne_left" / (std::to_string(kT0 + 100000) + ".png")).string(), small_raw(9, 0));
  write_labels((dir / "velodyne_left_labels" / (std::to_string(kT0) + ".label")).string(),
               std::vector<std::uint32_t>(bin0.size(), 40));
  std::vector<RadarOdometryRecord> odo;
  std::vector<InsRecord> ins;
  for (int i = 0; i < 10; ++i) {
    const Timestamp t = kT0 - 200000 + 50000 * i;
    odo.push_back({t + 50000, t, 1.0, 0.0, 0.0, t - 75000, t - 125000});
    InsRecord r;
    r.stamp_us = t;
    r.status = kInsSolutionGood;
    r.northing = 5735848.0 + i;
    r.easting = 620057.0;
    r.down = -114.0;
    r.utm_zone = "30U";
    ins.push_back(r);
  }
  write_radar_odometry_csv((dir / "gt/radar_odometry.csv").string(), odo);
  write_ins_csv((dir / "gps/ins.csv").string(), ins);
  return dir;
}

TEST(Traversal, PathsAndScanLookup) {
  const fs::path dir = write_traversal("traversal_paths");
  const Traversal t(dir.string() + "/");
  EXPECT_EQ(t.name(), "2019-01-10-14-36-48-radar-oxford-10k");
  ASSERT_EQ(t.velodyne_stamps().size(), 3u);
  EXPECT_EQ(t.labels_path(kT0), (dir / "velodyne_left_labels" / (std::to_string(kT0) + ".label")).string());
  EXPECT_TRUE(t.has_labels(kT0));
  EXPECT_FALSE(t.has_labels(kT0 + 50000));
  EXPECT_TRUE(t.has_ins());
  EXPECT_FALSE(t.has_gps());
  EXPECT_FALSE(t.has_vo());
  const VelodyneScan s0 = t.read_scan(kT0);
  EXPECT_EQ(t.read_scan_labels(kT0, s0.size()).size(), s0.size());
  const VelodyneScan s1 = t.read_scan(kT0 + 50000);  // only a .png
  EXPECT_EQ(s1.size(), 32u * 5u);
  EXPECT_EQ(s1.stamp_us, kT0 + 50000);
  EXPECT_EQ(s1.point_stamps_us.size(), s1.size());
  EXPECT_EQ(t.read_scan(kT0 + 100000).size(), 32u * 4u);  // the .bin wins over the .png
  EXPECT_EQ(t.velodyne_stamps_between(kT0 + 1, kT0 + 100000).size(), 2u);
  EXPECT_INPUT_ERROR(t.read_scan_labels(kT0, s0.size() + 1), "label count");
}

TEST(Traversal, MissingListedScanIsNamed) {
  const fs::path dir = write_traversal("traversal_missing");
  fs::remove(dir / "velodyne_left" / (std::to_string(kT0 + 50000) + ".png"));
  EXPECT_INPUT_ERROR(Traversal(dir.string()), "velodyne_left.timestamps: line 2", "lists scan 1547131046760002",
                     "1547131046760002.bin", "1547131046760002.png", "exists");
  EXPECT_INPUT_ERROR(Traversal((dir / "nope").string()), "expected a traversal folder");
  fs::remove(dir / "velodyne_left.timestamps");
  const Traversal no_scans(dir.string());
  EXPECT_FALSE(no_scans.has_velodyne());
  EXPECT_INPUT_ERROR(no_scans.velodyne_stamps(), "velodyne_left.timestamps", "no such file");
}

TEST(PointCloud, InsPosesPlaceScansInTheWorld) {
  const fs::path dir = write_traversal("cloud_ins");
  const Traversal t(dir.string());
  CloudOptions options;
  options.poses.poses = PoseSource::kIns;
  options.from_us = options.to_us = kT0;
  const PointCloud cloud = build_point_cloud(*open_source(t.dir()), options);
  const VelodyneScan scan = t.read_scan(kT0);
  ASSERT_EQ(cloud.size(), scan.size());
  // World = the first INS pose (at kT0 − 200 ms); the vehicle is 4 m further north at kT0.
  const Eigen::Isometry3d T_world_velo = Eigen::Translation3d(4, 0, 0) * sdk_extrinsics().T_ins_velo();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_TRUE(cloud.points[i].isApprox((T_world_velo * scan.points_sensor[i].cast<double>()).cast<float>(), 1e-5f));
  }
  EXPECT_EQ(cloud.intensity, scan.intensity);
  EXPECT_EQ(cloud.frame, "world");
}

TEST(PointCloud, SensorFrameOfSeveralScansUsesRelativeGroundTruth) {
  const fs::path dir = write_traversal("cloud_sensor");
  const Traversal t(dir.string());
  CloudOptions options;
  options.frame = CloudFrame::kSensor;
  options.to_us = kT0 + 50000;
  const PointCloud cloud = build_point_cloud(*open_source(t.dir()), options);  // no gps.csv needed: no alignment
  const VelodyneScan a = t.read_scan(kT0), b = t.read_scan(kT0 + 50000);
  ASSERT_EQ(cloud.size(), a.size() + b.size());
  EXPECT_TRUE(std::equal(a.points_sensor.begin(), a.points_sensor.end(), cloud.points.begin()));
  // The radar moved 1 m forward: in the (backward-facing) Velodyne frame the second scan shifts.
  const Eigen::Isometry3d T_rv = sdk_extrinsics().T_radar_velo();
  const Eigen::Isometry3d T_a_b = T_rv.inverse() * Eigen::Translation3d(1, 0, 0) * T_rv;
  EXPECT_TRUE(cloud.points[a.size()].isApprox((T_a_b * b.points_sensor[0].cast<double>()).cast<float>(), 1e-5f));
  EXPECT_EQ(cloud.frame, "velodyne_left@" + std::to_string(kT0));
}

TEST(PointCloud, OneRealScanInTheSensorFrameIsThatScanInFileOrder) {
  const Traversal t(test::robotcar_sample());
  CloudOptions options;
  options.frame = CloudFrame::kSensor;
  options.from_us = options.to_us = t.velodyne_stamps()[5];
  const PointCloud cloud = build_point_cloud(*open_source(t.dir()), options);
  const VelodyneScan scan = read_velodyne_bin(t.scan_path_bin(t.velodyne_stamps()[5]));
  EXPECT_EQ(cloud.points, scan.points_sensor);
  EXPECT_EQ(cloud.intensity, scan.intensity);
  const auto dir = test::scratch_dir("converters_cloud_real_sensor");
  write_point_cloud((dir / "scan.ply").string(), cloud);
  const PointCloud back = read_ply((dir / "scan.ply").string());
  EXPECT_EQ(back.points, scan.points_sensor);
  EXPECT_EQ(back.intensity, scan.intensity);
  write_point_cloud((dir / "scan.pcd").string(), cloud);
  const std::vector<char> pcd = test::read_bytes(dir / "scan.pcd");
  const std::string header(pcd.begin(), pcd.begin() + 400);
  EXPECT_NE(header.find("FIELDS x y z intensity"), std::string::npos) << header;
  EXPECT_NE(header.find("POINTS " + std::to_string(scan.size())), std::string::npos) << header;
  EXPECT_NE(header.find("DATA binary"), std::string::npos) << header;
  EXPECT_TRUE(test::no_temporary_files(dir));
  EXPECT_INPUT_ERROR(write_point_cloud((dir / "scan.xyz").string(), cloud), "scan.xyz", ".pcd or .ply");
}

TEST(PointCloud, RealScansInTheWorldWithGroundTruth) {
  const Traversal t(test::robotcar_sample());
  CloudOptions options;
  options.from_us = t.velodyne_stamps()[0];
  options.to_us = t.velodyne_stamps()[2];
  const PointCloud cloud = build_point_cloud(*open_source(t.dir()), options);
  const GroundTruthResult gt = align_ground_truth(t, world_frame_of(t), PoseOptions{});
  const VelodyneScan a = t.read_scan(t.velodyne_stamps()[0]);
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) total += t.read_scan(t.velodyne_stamps()[i]).size();
  ASSERT_EQ(cloud.size(), total);
  const Eigen::Isometry3d& T0 = gt.T_world_velo.poses()[0].T_world_body;
  EXPECT_TRUE(cloud.points[100].isApprox((T0 * a.points_sensor[100].cast<double>()).cast<float>(), 1e-5f));
  options.from_us = 1;
  options.to_us = 2;
  EXPECT_INPUT_ERROR(build_point_cloud(*open_source(t.dir()), options), "expected at least one scan stamp in [1, 2]");
  options = CloudOptions{};
  options.poses.poses = PoseSource::kIns;
  EXPECT_INPUT_ERROR(build_point_cloud(*open_source(t.dir()), options), "ins.csv", "cannot open");
}

TEST(PointCloud, BrokenPly) {
  const auto dir = test::scratch_dir("converters_ply_bad");
  test::write_text(dir / "a.ply", "ply\nformat ascii 1.0\nend_header\n");
  EXPECT_INPUT_ERROR(read_ply((dir / "a.ply").string()), "a.ply: header", "binary little-endian");
  PointCloud cloud;
  cloud.points = {Eigen::Vector3f(1, 2, 3)};
  cloud.intensity = {4};
  write_ply((dir / "b.ply").string(), cloud);
  std::vector<char> bytes = test::read_bytes(dir / "b.ply");
  bytes.pop_back();
  test::write_bytes(dir / "c.ply", bytes);
  EXPECT_INPUT_ERROR(read_ply((dir / "c.ply").string()), "16 bytes of vertices, found 15 bytes");
  EXPECT_EQ(read_ply((dir / "b.ply").string()).points, cloud.points);
}

}  // namespace
}  // namespace steadymap
