// The sequence readers (source.h): KITTI and PCD fixtures written here, the real KITTI 00 poses and
// SemanticKITTI scans, layout detection and the bad inputs each reader refuses.
#include "steadymap/converters/source.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>

#include "converters_test_util.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;
using test::ScratchFiles;

// KITTI odometry sequence 00's Tr (lidar → camera 0), from its calib.txt.
constexpr const char* kTr00 =
    "Tr: 4.276802385584e-04 -9.999672484946e-01 -8.084491683471e-03 -1.198459927713e-02 -7.210626507497e-03 "
    "8.081198471645e-03 -9.999413164504e-01 -5.403984729748e-02 9.999738645903e-01 4.859485810390e-04 "
    "-7.206933692422e-03 -2.921968648686e-01\n";

void write_kitti_bin(const fs::path& path, const std::vector<std::array<float, 4>>& points) {
  std::ofstream out(path, std::ios::binary);
  for (const auto& p : points) out.write(reinterpret_cast<const char*>(p.data()), 16);
}

/// A KITTI sequence of 3 scans of 4 points; the camera drives k metres along its z axis (forward).
class KittiSource : public ScratchFiles {
 protected:
  void SetUp() override {
    ScratchFiles::SetUp();
    fs::create_directories(dir_ / "velodyne");
    fs::create_directories(dir_ / "labels");
    for (int k = 0; k < 3; ++k) {
      char name[16];
      std::snprintf(name, sizeof name, "%06d", k);
      write_kitti_bin(dir_ / "velodyne" / (std::string(name) + ".bin"),
                      {{{10.0f + k, 2.0f, -1.5f, 0.25f}}, {{-3.0f, -4.0f, 0.5f, 0.5f}}, {{0.0f, 7.0f, 1.0f, 0.0f}}, {{1.0f, 1.0f, -1.0f, 1.0f}}});
      write_labels((dir_ / "labels" / (std::string(name) + ".label")).string(), {10, 40, 50, static_cast<std::uint32_t>(252 + k)});
    }
    file("times.txt", "0.000000e+00\n1.037359e-01\n2.073381e-01\n");
    file("calib.txt", std::string("P0: 1 0 0 0 0 1 0 0 0 0 1 0\n") + kTr00);
    file("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n");
  }
};

TEST_F(KittiSource, ReadsScansLabelsTimesAndPosesInTheProjectFrames) {
  const std::unique_ptr<Source> s = open_source(dir_.string());
  ASSERT_EQ(s->format(), "kitti");
  EXPECT_EQ(s->stamps(), (std::vector<Timestamp>{0, 103736, 207338}));
  const VelodyneScan scan = s->read_scan(103736);
  ASSERT_EQ(scan.size(), 4u);
  EXPECT_EQ(scan.stamp_us, 103736);
  // x forward, y left, z up → x forward, y right, z down
  EXPECT_EQ(scan.points_sensor[0], Eigen::Vector3f(11.0f, -2.0f, 1.5f));
  EXPECT_EQ(scan.points_sensor[1], Eigen::Vector3f(-3.0f, 4.0f, -0.5f));
  EXPECT_FLOAT_EQ(scan.intensity[1], 0.5f);
  EXPECT_TRUE(s->motion_compensated());
  ASSERT_TRUE(s->has_labels(207338));
  EXPECT_EQ(s->read_scan_labels(207338, 4), (std::vector<std::uint32_t>{10, 40, 50, 254}));
  EXPECT_EQ(s->label_file_name(103736), "000001.label");
  // The camera 1 m along its z (forward): the lidar 1 m along x, no rotation, Tr cancelled.
  ASSERT_TRUE(s->has_poses());
  const SensorTrajectory poses = s->ground_truth({}).trajectory;
  const Eigen::Isometry3d T1 = poses.T_world_sensor(103736), T2 = poses.T_world_sensor(207338);
  EXPECT_NEAR(T1.translation().x(), 0.99997386, 1e-7);  // Tr's lidar x is 0.0072 rad off the camera's z
  EXPECT_NEAR(T1.translation().norm(), 1.0, 1e-7);  // Tr orthonormal to its printed digits
  EXPECT_NEAR(T2.translation().norm(), 2.0, 2e-7);
  EXPECT_NEAR(std::abs(T1.translation().y()), 4.86e-4, 1e-6);
  EXPECT_TRUE(T1.linear().isIdentity(1e-12));
  EXPECT_TRUE(poses.T_world_sensor(0).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
}

TEST_F(KittiSource, RefusesMissingCalibPoseCountAndShortLabels) {
  fs::remove(dir_ / "calib.txt");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "calib.txt", "expected the KITTI calibration with Tr");
  file("calib.txt", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "calib.txt", "Tr: <12 numbers>");
  file("calib.txt", kTr00);
  file("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "poses.txt", "expected 3 poses (one per scan in velodyne/), found 2");
  file("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "poses.txt", "line 3", "expected 12 numbers");
  file("poses.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 1\n1 0 0 0 0 1 0 0 0 0 1 2\n");
  file("times.txt", "0\n0.1\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string()), "times.txt", "expected 3 times");
  file("times.txt", "0\n0.1\n0.2\n");
  write_labels((dir_ / "labels" / "000001.label").string(), {1, 2, 3});
  const std::unique_ptr<Source> s = open_source(dir_.string());
  EXPECT_INPUT_ERROR(s->read_scan_labels(100000, 4), "000001.label", "expected 4 labels (one per scan point), found 3");
  SourceOptions pcd;
  pcd.format = "pcd";
  EXPECT_INPUT_ERROR(open_source(dir_.string(), pcd), dir_.string(), "expected PCD scans");
}

TEST(KittiRealData, Sequence00PosesThroughTr) {
  const std::string poses = test::shared_data("kitti_odometry_poses/KITTI_00_gt.txt").string();
  const std::string times = test::shared_data("kitti_odometry_poses/KITTI_00_gt_times.txt").string();
  const std::vector<Eigen::Isometry3d> P = read_kitti_poses(poses);
  const std::vector<Timestamp> t = read_kitti_times(times);
  ASSERT_EQ(P.size(), 4541u);
  ASSERT_EQ(t.size(), 4541u);
  EXPECT_EQ(t.back(), 470581600);
  const fs::path dir = test::scratch_dir("kitti00_calib");
  test::write_text(dir / "calib.txt", kTr00);
  const std::vector<Eigen::Isometry3d> T = kitti_lidar_poses(P, read_kitti_calib_tr((dir / "calib.txt").string()));
  double length = 0.0, max_height = 0.0;
  for (std::size_t i = 1; i < T.size(); ++i) {
    length += (T[i].translation() - T[i - 1].translation()).norm();
    max_height = std::max(max_height, std::abs(T[i].translation().z()));
  }
  EXPECT_NEAR(length, 3724.19, 2.0);  // KITTI 00 is 3.72 km (the camera's path: 3724.19 m; the lidar's 0.27 m lever arm shortens it in turns)
  EXPECT_LT(max_height, 25.0);       // a drive on roads: the world z (down) stays within the camera's y range
  EXPECT_TRUE(T.front().isApprox(Eigen::Isometry3d::Identity(), 1e-6));
  // The lidar sits 0.27 m behind camera 0 (Tr): the last lidar position is the camera's moved by
  // the rotated lever arm, its x forward ≈ the camera's z, its y right ≈ the camera's x.
  const Eigen::Vector3d cam_last = P.back().translation();
  EXPECT_NEAR(T.back().translation().x(), cam_last.z(), 1.0);
  EXPECT_NEAR(T.back().translation().y(), cam_last.x(), 1.0);
}

TEST(KittiRealData, SemanticKittiScansAndLabelsInTheZDownFrame) {
  // sequences/00 of the tiny sample opens as it is (no times, no poses)
  const std::string tiny = test::shared_data("semantickitti/mmdet3d_tiny/sequences/00").string();
  const std::unique_ptr<Source> t = open_source(tiny);
  ASSERT_EQ(t->format(), "kitti");
  ASSERT_EQ(t->stamps().size(), 1u);
  EXPECT_FALSE(t->has_poses());
  EXPECT_INPUT_ERROR((void)t->ground_truth({}), tiny, "expected sensor poses");
  EXPECT_EQ(t->read_scan_labels(0, t->read_scan(0).size()).size(), 50u);
  // two real scans of sequence 08 in a KITTI layout
  const fs::path seq = test::scratch_dir("semantickitti_08");
  fs::create_directories(seq / "velodyne");
  fs::create_directories(seq / "labels");
  for (const char* n : {"000720", "001500"}) {
    fs::create_symlink(test::shared_data(std::string("semantickitti/ssc_seq08_loop_pair/") + n + ".bin"), seq / "velodyne" / (std::string(n) + ".bin"));
    fs::create_symlink(test::shared_data(std::string("semantickitti/ssc_seq08_loop_pair/") + n + ".label"), seq / "labels" / (std::string(n) + ".label"));
  }
  const std::unique_ptr<Source> s = open_source(seq.string());
  ASSERT_EQ(s->stamps(), (std::vector<Timestamp>{0, 100000}));
  EXPECT_EQ(s->label_file_name(100000), "001500.label");
  const VelodyneScan scan = s->read_scan(0);
  const SemanticKittiScan raw = read_semantickitti_bin((seq / "velodyne" / "000720.bin").string());
  ASSERT_EQ(scan.size(), 126661u);
  for (std::size_t i = 0; i < scan.size(); i += 97) {
    EXPECT_EQ(scan.points_sensor[i], Eigen::Vector3f(raw.points_sensor[i].x(), -raw.points_sensor[i].y(), -raw.points_sensor[i].z()));
  }
  const std::vector<std::uint32_t> labels = s->read_scan_labels(0, scan.size());
  // Road points (40) lie below the sensor: z down, the HDL-64E 1.73 m above the road.
  std::vector<float> road_z;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (semantic_of(labels[i]) == 40 && scan.points_sensor[i].head<2>().norm() < 20.0f) road_z.push_back(scan.points_sensor[i].z());
  }
  ASSERT_GT(road_z.size(), 10000u);
  std::nth_element(road_z.begin(), road_z.begin() + road_z.size() / 2, road_z.end());
  EXPECT_NEAR(road_z[road_z.size() / 2], 1.73, 0.25);
}

/// PCD scans with VIEWPOINT, one per encoding.
class PcdSource : public ScratchFiles {
 protected:
  PcdScan scan(int k) const {
    PcdScan s;
    s.points = {{1.5f + k, 2.25f, -0.125f}, {-3.0f, 4.0f, 5.0f}, {0.1f, 0.2f, 0.3f}};
    s.intensity = {10.0f, 20.0f, 30.0f};
    s.labels = {10, 40, static_cast<std::uint32_t>(99 + k)};
    s.viewpoint = Eigen::Translation3d(1.0 + k, 2.0, 3.0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    return s;
  }
  void write_all() {
    const char* enc[] = {"ascii", "binary", "binary_compressed"};
    for (int k = 0; k < 3; ++k) write_pcd_scan((dir_ / ("00000" + std::to_string(k) + ".pcd")).string(), scan(k), enc[k]);
  }
};

TEST_F(PcdSource, ReadsAsciiBinaryAndCompressedWithViewpoint) {
  write_all();
  const std::unique_ptr<Source> s = open_source(dir_.string());
  ASSERT_EQ(s->format(), "pcd");
  EXPECT_EQ(s->stamps(), (std::vector<Timestamp>{0, 100000, 200000}));  // no times.txt: 0.1 s apart
  for (int k = 0; k < 3; ++k) {
    const Timestamp t = s->stamps()[static_cast<std::size_t>(k)];
    const VelodyneScan v = s->read_scan(t);
    ASSERT_EQ(v.size(), 3u) << k;
    EXPECT_EQ(v.points_sensor[0], Eigen::Vector3f(1.5f + k, -2.25f, 0.125f)) << k;
    EXPECT_EQ(v.points_sensor[2], Eigen::Vector3f(0.1f, -0.2f, -0.3f)) << k;
    EXPECT_EQ(v.intensity, (std::vector<float>{10.0f, 20.0f, 30.0f})) << k;
    ASSERT_TRUE(s->has_labels(t));
    EXPECT_EQ(s->read_scan_labels(t, 3), (std::vector<std::uint32_t>{10, 40, static_cast<std::uint32_t>(99 + k)})) << k;
    // VIEWPOINT (1 + k, 2, 3), yaw +90° about z up → (1 + k, −2, −3), yaw −90° about z down.
    const Eigen::Isometry3d T = s->ground_truth({}).trajectory.T_world_sensor(t);
    EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1.0 + k, -2.0, -3.0), 1e-5)) << T.translation().transpose();
    EXPECT_NEAR(std::atan2(T.linear()(1, 0), T.linear()(0, 0)), -M_PI / 2, 1e-5);
  }
  EXPECT_INPUT_ERROR(s->read_scan_labels(0, 4), "000000.pcd", "expected 4 labels");
}

TEST_F(PcdSource, TumPosesGiveStampsAndPoses) {
  write_all();
  const std::string tum = file("poses.tum", "10.0 5 0 0 0 0 0 1\n10.5 6 0 0 0 0 0 1\n11.0 7 0 1 0 0 0 1\n");
  SourceOptions o;
  o.poses_tum = tum;
  const std::unique_ptr<Source> s = open_source(dir_.string(), o);
  EXPECT_EQ(s->stamps(), (std::vector<Timestamp>{10000000, 10500000, 11000000}));
  EXPECT_TRUE(s->ground_truth({}).trajectory.T_world_sensor(11000000).translation().isApprox(Eigen::Vector3d(7.0, 0.0, -1.0), 1e-9));
  file("poses.tum", "10.0 5 0 0 0 0 0 1\n10.5 6 0 0 0 0 0 1\n");
  EXPECT_INPUT_ERROR(open_source(dir_.string(), o), "poses.tum", "expected 3 poses (one per PCD scan");
}

TEST_F(PcdSource, RefusesAPcdWithoutXyz) {
  file("000000.pcd",
       "# .PCD v0.7\nVERSION 0.7\nFIELDS a b z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const std::unique_ptr<Source> s = open_source(dir_.string());
  EXPECT_INPUT_ERROR(s->read_scan(0), "000000.pcd", "expected the fields x, y and z", "no x", "no y");
  EXPECT_FALSE(s->has_labels(0));
}

TEST_F(ScratchFiles, DetectionNamesTheFolderAndWhatWasLookedFor) {
  EXPECT_INPUT_ERROR(open_source(dir_.string()), dir_.string(), "velodyne_left.timestamps", "velodyne/*.bin", "*.pcd");
  EXPECT_INPUT_ERROR(open_source((dir_ / "missing").string()), "missing", "expected a traversal folder");
  EXPECT_INPUT_ERROR((void)parse_source_format("las"), "--format", "robotcar, kitti, pcd or mcap");
  fs::create_directories(dir_ / "pcd");
  PcdScan p;
  p.points = {{1, 2, 3}};
  write_pcd_scan((dir_ / "pcd" / "000000.pcd").string(), p, "binary");
  EXPECT_EQ(detect_source_format(dir_.string()), "pcd");  // the benchmarks' <seq>/pcd/ layout
  EXPECT_EQ(detect_source_format(test::robotcar_sample()), "robotcar");
  SourceOptions kitti;
  kitti.format = "kitti";
  EXPECT_INPUT_ERROR(open_source(dir_.string(), kitti), "velodyne", "expected KITTI scans");
}

}  // namespace
}  // namespace steadymap
