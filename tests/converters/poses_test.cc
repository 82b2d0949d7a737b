// Radar odometry chaining, the world frame (paper eq. 3) and INS poses: known answers and the
// broken inputs each must refuse.
#include <cmath>

#include "converters_test_util.h"
#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/radar_odometry.h"

namespace steadymap {
namespace {

const std::string kOdoHeader =
    "source_timestamp,destination_timestamp,x,y,z,roll,pitch,yaw,source_radar_timestamp,destination_radar_timestamp\n";

std::string odo_row(Timestamp src, Timestamp dst, double x, double y, double yaw, const std::string& z = "0.000000") {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%lld,%lld,%.6f,%.6f,%s,-0.000000,0.000000,%.6f,%lld,%lld\n",
                static_cast<long long>(src), static_cast<long long>(dst), x, y, z.c_str(), yaw,
                static_cast<long long>(src - 125000), static_cast<long long>(dst - 125000));
  return buf;
}

class Poses : public test::ScratchFiles {};

TEST_F(Poses, ChainIsTDestinationTimesIncrement) {
  // Drive 1 m forward, turn +90° (clockwise seen from above in x-forward/y-right/z-down), 1 m on.
  const auto rows = read_radar_odometry_csv(
      file("odo.csv", kOdoHeader + odo_row(2000000, 1000000, 1, 0, M_PI / 2) + odo_row(3000000, 2000000, 1, 0, 0)));
  const Trajectory T = chain_radar_odometry(rows);
  ASSERT_EQ(T.size(), 3u);
  EXPECT_EQ(T.first_stamp(), 1000000);  // identity at the first destination stamp
  EXPECT_TRUE(T.poses()[0].T_world_body.isApprox(Eigen::Isometry3d::Identity()));
  const Eigen::Vector3d p2 = T.poses()[2].T_world_body.translation();
  EXPECT_NEAR(p2.x(), 1.0, 1e-6);  // after the turn, forward is +y (to the right)
  EXPECT_NEAR(p2.y(), 1.0, 1e-6);
  EXPECT_NEAR(to_pose2(T.poses()[2].T_world_body).yaw, M_PI / 2, 1e-6);
  Eigen::Isometry3d mid;
  ASSERT_TRUE(T.at(2500000, &mid));
  EXPECT_NEAR(mid.translation().y(), 0.5, 1e-6);
  EXPECT_EQ(rows[0].source_radar_stamp_us, 1875000);
}

TEST_F(Poses, RadarOdometryBroken) {
  const std::string ok = odo_row(2000000, 1000000, 1, 0, 0);
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("chain.csv", kOdoHeader + ok + odo_row(3000000, 2100000, 1, 0, 0))),
                     "chain.csv: line 3", "broken odometry chain", "source_timestamp 2000000, found 2100000");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("z.csv", kOdoHeader + odo_row(2000000, 1000000, 1, 0, 0, "0.5"))),
                     "line 2, column 'z'", "expected 0 (SE(2) ground truth), found 0.5");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("order.csv", kOdoHeader + odo_row(1000000, 2000000, 1, 0, 0))),
                     "line 2", "source stamp after the destination");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("yaw.csv", kOdoHeader + odo_row(2000000, 1000000, 1, 0, 4.0))),
                     "column 'yaw'", "|yaw| ≤ π");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("cols.csv", kOdoHeader + "2000000,1000000,1,0\n")),
                     "expected 10 comma-separated fields, found 4");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("none.csv", kOdoHeader)), "expected at least one odometry row");
  std::string garbage = ok;
  garbage.replace(garbage.find("1.000000"), 8, "1.0.0");
  EXPECT_INPUT_ERROR(read_radar_odometry_csv(file("garbage.csv", kOdoHeader + garbage)), "column 'x'", "found '1.0.0'");
  std::vector<RadarOdometryRecord> broken =
      read_radar_odometry_csv(file("good.csv", kOdoHeader + ok + odo_row(3000000, 2000000, 1, 0, 0)));
  broken[1].destination_stamp_us = 1;
  EXPECT_INPUT_ERROR(chain_radar_odometry(broken), "record 1", "broken odometry chain");
}

TEST_F(Poses, RealGroundTruthChainsOverTheWholeTraversal) {
  const auto rows = read_radar_odometry_csv(test::robotcar_sample() + "/gt/radar_odometry.csv");
  ASSERT_EQ(rows.size(), 2249u);
  const Trajectory T = chain_radar_odometry(rows);
  EXPECT_EQ(T.size(), 2250u);
  EXPECT_EQ(T.first_stamp(), 1547131014477724);
  EXPECT_EQ(T.last_stamp(), 1547131576798364);
  const auto other = read_radar_odometry_csv(
      test::shared_data("oxford_radar_robotcar_2019-01-10-11-46-21_gt/gt/radar_odometry.csv").string());
  EXPECT_GT(chain_radar_odometry(other).size(), 1000u);
}

std::vector<InsRecord> ins_rows() {
  std::vector<InsRecord> rows(4);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    InsRecord& r = rows[i];
    r.stamp_us = 1000000 + 20000 * static_cast<Timestamp>(i);
    r.status = i == 0 ? "INS_ALIGNING" : kInsSolutionGood;
    r.good = i != 0;
    r.northing = 5735848.0 + static_cast<double>(i);
    r.easting = 620057.0;
    r.down = -114.0;
    r.utm_zone = "30U";
    r.yaw = 0.5;
    r.pitch = 0.01;
  }
  return rows;
}

TEST_F(Poses, WorldFrameIsTheFirstGoodInsPose) {
  write_ins_csv((dir_ / "ins.csv").string(), ins_rows());
  const InsLog log = read_ins_csv((dir_ / "ins.csv").string());
  EXPECT_EQ(log.not_good, 1u);
  const WorldFrame world = world_frame_from_ins(log);
  EXPECT_EQ(world.origin_stamp_us, 1020000);  // row 0 is INS_ALIGNING
  EXPECT_EQ(world.utm_zone, "30U");
  EXPECT_DOUBLE_EQ(world.origin_ned.x(), 5735849.0);
  EXPECT_DOUBLE_EQ(world.origin_rpy.z(), 0.5);
  const Trajectory T = ins_trajectory(log, world);
  ASSERT_EQ(T.size(), 3u);                                                               // GOOD rows only
  EXPECT_TRUE(T.poses()[0].T_world_body.isApprox(Eigen::Isometry3d::Identity(), 1e-9));  // eq. (3): T̃_0 = I
  // One metre north, seen from a frame yawed by 0.5 rad: x = cos(0.5), y = −sin(0.5) (about).
  const Eigen::Vector3d p = T.poses()[1].T_world_body.translation();
  EXPECT_NEAR(p.x(), std::cos(0.5) * std::cos(0.01), 1e-6);
  EXPECT_NEAR(p.y(), -std::sin(0.5), 1e-6);
  Eigen::Isometry3d mid;  // correct interpolation fraction (the SDK's integer division is a bug)
  ASSERT_TRUE(T.at(1050000, &mid));
  EXPECT_NEAR(mid.translation().x(), 1.5 * std::cos(0.5) * std::cos(0.01), 1e-6);
}

TEST_F(Poses, InsBrokenForPoses) {
  std::vector<InsRecord> rows = ins_rows();
  for (InsRecord& r : rows) r.status = "INS_HIGH_VARIANCE";
  write_ins_csv((dir_ / "bad.csv").string(), rows);
  const InsLog log = read_ins_csv((dir_ / "bad.csv").string());
  EXPECT_EQ(log.not_good, 4u);
  EXPECT_INPUT_ERROR(world_frame_from_ins(log), "bad.csv", "INS_SOLUTION_GOOD", "found 4 rows, none good");
  rows = ins_rows();
  rows[3].utm_zone = "31U";
  write_ins_csv((dir_ / "zone.csv").string(), rows);
  const InsLog zone = read_ins_csv((dir_ / "zone.csv").string());
  EXPECT_INPUT_ERROR(ins_trajectory(zone, world_frame_from_ins(zone)), "zone.csv", "stamp 1060000",
                     "expected UTM zone 30U", "found 31U");
}

TEST_F(Poses, GpsWorldFrameHasYawZero) {
  const auto fixes = read_gps_csv(test::robotcar_sample() + "/gps/gps.csv");
  const WorldFrame world = world_frame_from_gps(fixes, "gps.csv");
  EXPECT_TRUE(world.T_ned_world.linear().isIdentity());
  EXPECT_DOUBLE_EQ(world.origin_ned.x(), 5736000.133896);
  const auto p = gps_positions(fixes, world);
  EXPECT_NEAR(p.front().p.norm(), 0.0, 1e-9);
  EXPECT_NEAR(p[1].p.x(), 5736000.135991 - 5736000.133896, 1e-7);
}

TEST_F(Poses, InsVelodynePosesRefuseGaps) {
  std::vector<StampedPose> poses = {{0, Eigen::Isometry3d::Identity()},
                                    {20000, Eigen::Isometry3d::Identity()},
                                    {900000, Eigen::Isometry3d::Identity()}};
  const Trajectory T(poses);
  const Eigen::Isometry3d T_ins_velo = sdk_extrinsics().T_ins_velo();
  const Trajectory ok = ins_velodyne_trajectory(T, T_ins_velo, {0, 10000, 20000}, 200000);
  EXPECT_TRUE(ok.poses()[1].T_world_body.isApprox(T_ins_velo));
  EXPECT_INPUT_ERROR(ins_velodyne_trajectory(T, T_ins_velo, {500000}, 200000), "scan stamp 500000", "at most 200000");
  EXPECT_INPUT_ERROR(ins_velodyne_trajectory(T, T_ins_velo, {1000000}, 200000), "scan stamp 1000000");
}

}  // namespace
}  // namespace steadymap
