// align_ground_truth on a synthetic traversal with an ins.csv (what the simulator writes): a
// known T_ned_G, level extrinsics in <traversal>/extrinsics/, INS rows derived from the true
// radar poses, the first rows not good. The fit must recover the truth to the files' precision.
#include "steadymap/converters/ground_truth.h"

#include <cmath>

#include "converters_test_util.h"
#include "steadymap/converters/timestamps.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;
constexpr Timestamp kStart = 1547131014000000;
const Pose2 kNedG{5735848.0, 620057.0, 0.7};  ///< the true pose of frame G in UTM NED (at down −110 m)

Eigen::Isometry3d T_ned_G() { return Eigen::Translation3d(0, 0, -110.0) * to_isometry(kNedG); }

std::vector<RadarOdometryRecord> curve() {
  std::vector<RadarOdometryRecord> rows;
  for (int i = 0; i < 240; ++i) {  // 60 s at 4 Hz, 2 m per step, turning
    const Timestamp dst = kStart + 250000 * i;
    rows.push_back({dst + 250000, dst, 2.0, 0.05, 0.01 * std::sin(0.05 * i), dst + 125000, dst - 125000});
  }
  return rows;
}

fs::path write_ins_traversal(const std::string& name) {
  const fs::path dir = test::scratch_dir("converters_" + name) / "traversal";
  fs::create_directories(dir / "gt");
  fs::create_directories(dir / "gps");
  fs::create_directories(dir / "extrinsics");
  fs::create_directories(dir / "velodyne_left");
  test::write_text(dir / "extrinsics/ins.txt", "-1.7132 0.1181 1.1948 0 0 0.0050\n");
  test::write_text(dir / "extrinsics/radar.txt", "-0.71813 0.12 -0.54479 0 0 0\n");
  test::write_text(dir / "extrinsics/velodyne_left.txt", "-0.60072 -0.34077 -0.26837 -0.0053948 -0.041998 -3.1337\n");
  const std::vector<RadarOdometryRecord> rows = curve();
  write_radar_odometry_csv((dir / "gt/radar_odometry.csv").string(), rows);
  const Trajectory T_G_radar = chain_radar_odometry(read_radar_odometry_csv((dir / "gt/radar_odometry.csv").string()));
  const Extrinsics extrinsics = read_extrinsics_dir((dir / "extrinsics").string());
  std::vector<InsRecord> ins;
  for (Timestamp t = kStart; t <= T_G_radar.last_stamp(); t += 20000) {  // 50 Hz
    Eigen::Isometry3d T_G_r;
    if (!T_G_radar.at(t, &T_G_r)) continue;
    const Eigen::Isometry3d T_ned_ins = T_ned_G() * T_G_r * extrinsics.T_ins_radar().inverse();
    InsRecord r;
    r.stamp_us = t;
    r.good = t >= kStart + 1000000;  // the first second is still aligning
    r.status = r.good ? kInsSolutionGood : "INS_ALIGNING";
    r.northing = T_ned_ins.translation().x();
    r.easting = T_ned_ins.translation().y();
    r.down = T_ned_ins.translation().z();
    r.utm_zone = "30U";
    // Level extrinsics and planar GT: the INS attitude is a pure yaw (roll = pitch = 0).
    r.yaw = wrap_angle(std::atan2(T_ned_ins.linear()(1, 0), T_ned_ins.linear()(0, 0)));
    ins.push_back(r);
  }
  write_ins_csv((dir / "gps/ins.csv").string(), ins);
  std::vector<FrameStamp> frames;
  for (int i = 0; i < 5; ++i) {
    frames.push_back({kStart + 10000000 + 50000 * i, 1});
    VelodyneScan scan;
    scan.points_sensor = {hdl32_point(3, 10.0, 1.0)};
    scan.intensity = {7};
    write_velodyne_bin((dir / "velodyne_left" / (std::to_string(frames.back().stamp_us) + ".bin")).string(), scan);
  }
  write_timestamps((dir / "velodyne_left.timestamps").string(), frames);
  return dir;
}

TEST(GroundTruth, InsAlignmentRecoversTheTruth) {
  const Traversal traversal(write_ins_traversal("ground_truth_ins").string());
  const GroundTruthResult r = align_ground_truth(traversal, world_frame_of(traversal), PoseOptions{});
  EXPECT_EQ(r.odometry, PoseSource::kIns);
  EXPECT_EQ(r.ins_not_good, 50u);
  EXPECT_EQ(r.extrinsics.source, traversal.extrinsics_dir());
  EXPECT_EQ(r.world.origin_stamp_us, kStart + 1000000);  // the first GOOD row
  EXPECT_TRUE(r.alignment.converged);
  EXPECT_LT(r.alignment.rmse_m, 2e-3);     // only the files' 6-decimal rounding
  EXPECT_EQ(r.alignment.num_pairs, 237u);  // GT stamps within the GOOD INS span
  // Expected T_world_G = inv(T_ned_world) · T_ned_G, planar because the INS is level here.
  const Eigen::Isometry3d expected = r.world.T_ned_world.inverse() * T_ned_G();
  const Pose2 e = to_pose2(expected);
  EXPECT_NEAR(r.alignment.T_world_G.x, e.x, 2e-3);
  EXPECT_NEAR(r.alignment.T_world_G.y, e.y, 2e-3);
  EXPECT_NEAR(wrap_angle(r.alignment.T_world_G.yaw - e.yaw), 0.0, 1e-4);
  EXPECT_NEAR(r.alignment.z_world_m, expected.translation().z(), 2e-3);  // the radar's true height
  ASSERT_EQ(r.T_world_velo.size(), 5u);
  Eigen::Isometry3d T_world_radar;
  ASSERT_TRUE(r.T_world_radar.at(kStart + 10000000, &T_world_radar));
  EXPECT_TRUE(r.T_world_velo.poses()[0].T_world_body.isApprox(T_world_radar * r.extrinsics.T_radar_velo(), 1e-12));
  // INS-based Velodyne poses agree with the aligned ground truth.
  const Trajectory ins = ins_velodyne_trajectory(ins_trajectory(traversal.read_ins(), r.world),
                                                 r.extrinsics.T_ins_velo(), traversal.velodyne_stamps(), 100000);
  for (std::size_t i = 0; i < ins.size(); ++i) {
    EXPECT_LT((ins.poses()[i].T_world_body.translation() - r.T_world_velo.poses()[i].T_world_body.translation()).norm(),
              5e-3);
  }
}

TEST(GroundTruth, ReferenceTraversalDefinesTheWorld) {
  const Traversal traversal(write_ins_traversal("ground_truth_reference").string());
  const Traversal sample(test::robotcar_sample());
  // The sample (GPS only) as the reference: world = its first GPS fix, axes along NED.
  const GroundTruthResult r = align_ground_truth(traversal, world_frame_of(sample), PoseOptions{});
  EXPECT_EQ(r.world.source.rfind("gps ", 0), 0u);
  EXPECT_LT(r.alignment.rmse_m, 2e-3);
  Eigen::Isometry3d T;
  ASSERT_TRUE(r.T_world_radar.at(kStart + 250000 * 10, &T));
  const Eigen::Isometry3d expected = r.world.T_ned_world.inverse() * T_ned_G();
  EXPECT_NEAR(to_pose2(r.alignment.T_world_G_3d()).yaw, 0.7, 1e-4);
  EXPECT_NEAR(r.alignment.T_world_G.x, expected.translation().x(), 2e-3);
}

// The planar ground truth keeps its x, y, yaw and takes z, roll, pitch from the INS (here: a road
// climbing at 0.1 rad, the radar mounted 0.3 m above the INS and pitched 0.05 rad).
TEST(GroundTruth, InsElevationLiftsThePlanarGroundTruth) {
  std::vector<StampedPose> planar, ins;
  for (int k = 0; k <= 10; ++k) {
    const double x = 2.0 * k;
    planar.push_back({1000000 * k, se3_from_xyzrpy(x + 0.4, 0.1 * k, 0.0, 0.0, 0.0, 0.02 * k)});
    ins.push_back({1000000 * k, se3_from_xyzrpy(x, 0.0, -0.2 * k, 0.01, 0.1, 0.0)});
  }
  const Eigen::Isometry3d T_ins_radar = se3_from_xyzrpy(0.0, 0.0, -0.3, 0.0, 0.05, 0.0);
  const Trajectory lifted = with_ins_elevation(Trajectory(planar), Trajectory(ins), T_ins_radar);
  ASSERT_EQ(lifted.poses().size(), planar.size());
  for (std::size_t k = 0; k < planar.size(); ++k) {
    const Eigen::Isometry3d& T = lifted.poses()[k].T_world_body;
    const Eigen::Isometry3d expected_attitude = ins[k].T_world_body * T_ins_radar;
    EXPECT_NEAR(T.translation().x(), planar[k].T_world_body.translation().x(), 1e-12);
    EXPECT_NEAR(T.translation().y(), planar[k].T_world_body.translation().y(), 1e-12);
    EXPECT_NEAR(T.translation().z(), expected_attitude.translation().z(), 1e-12);
    const Eigen::Matrix3d& R = T.linear();
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), 0.02 * static_cast<double>(k), 1e-9);  // yaw: the ground truth's
    const Eigen::Matrix3d& A = expected_attitude.linear();  // pitch ≈ 0.15 (INS 0.1 + mount 0.05), roll ≈ 0.01
    EXPECT_NEAR(std::asin(-R(2, 0)), std::asin(-A(2, 0)), 1e-9);
    EXPECT_NEAR(std::atan2(R(2, 1), R(2, 2)), std::atan2(A(2, 1), A(2, 2)), 1e-9);
    EXPECT_NEAR(std::asin(-R(2, 0)), 0.15, 1e-4);
  }
}

}  // namespace
}  // namespace steadymap
