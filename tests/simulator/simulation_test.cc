// The files of a simulated data set read back through the converters' readers and match what the
// generator computed: points, ring order, raw images, stamps, labels, truth, INS, GPS and the
// radar-odometry chain. Uses the "test" preset: the tiny town, two traversals of 2.5 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "simulator_test_util.h"
#include "steadymap/converters/extrinsics.h"
#include "steadymap/converters/gps.h"
#include "steadymap/converters/ins.h"
#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/radar_odometry.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/timestamps.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/simulator/labels.h"
#include "steadymap/simulator/nav.h"
#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/writers.h"

namespace steadymap {
namespace {

namespace fs = std::filesystem;
using test::SimulatedData;

TEST_F(SimulatedData, PresetJsonListsTheTraversalsInOrder) {
  std::ifstream in(dir() / "preset.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["traversals"].size(), 2u);
  EXPECT_EQ(j["traversals"][0]["name"], spec(0).name);
  EXPECT_EQ(j["traversals"][0]["day"], 0);
  EXPECT_EQ(j["traversals"][0]["mapping"], true);
  EXPECT_EQ(j["traversals"][1]["day"], 1);
  EXPECT_EQ(j["traversals"][1]["mapping"], false);
  EXPECT_EQ(spec(0).name.size(), std::string("2019-01-10-10-59-17-radar-oxford-10k").size());
  EXPECT_EQ(spec(0).name.substr(0, 11), "2019-01-10-");
  EXPECT_EQ(spec(1).name.substr(0, 11), "2019-01-11-");
  EXPECT_TRUE(fs::exists(dir() / "world_frame.json"));
  EXPECT_FALSE(fs::exists(dir() / (spec(0).name + ".partial")));
}

TEST_F(SimulatedData, OpensAsARobotCarTraversal) {
  const steadymap::Traversal t(folder(0).string());
  EXPECT_EQ(t.name(), spec(0).name);
  ASSERT_TRUE(t.has_velodyne() && t.has_ins() && t.has_gps() && t.has_radar_odometry());
  ASSERT_EQ(t.velodyne_stamps().size(), traversal(0).scans().size());
  const Timestamp stamp = t.velodyne_stamps()[3];
  const VelodyneScan scan = t.read_scan(stamp);
  EXPECT_EQ(t.read_scan_labels(stamp, scan.size()).size(), scan.size());
  EXPECT_EQ(load_extrinsics(t.dir(), "").source.find("built-in"), std::string::npos) << "reads the traversal's extrinsics/";
}

TEST_F(SimulatedData, BinIsTheGeneratorsScanRingByRing) {
  const sim::Traversal& trav = traversal(0);
  sim::CastScratch scratch;
  const std::size_t k = 17;
  const sim::SimScan scan = trav.generate_scan(k, scratch);
  const std::vector<float> expected = sim::planar_points(scan, sim::bin_order(scan));
  const fs::path bin = folder(0) / "velodyne_left" / (std::to_string(scan.timing.stamp_us) + ".bin");
  const std::vector<char> bytes = test::read_bytes(bin);
  ASSERT_EQ(bytes.size(), expected.size() * sizeof(float));
  EXPECT_EQ(std::memcmp(bytes.data(), expected.data(), bytes.size()), 0);

  const VelodyneScan read = read_velodyne_bin(bin.string());
  ASSERT_EQ(read.size(), scan.valid_count());
  // Azimuth (SDK: x = sin(az)·…, y = −cos(az)·…) measured from the scan's first column must not
  // decrease inside a ring.
  double previous = -1.0;
  for (std::size_t i = 0; i < read.size(); ++i) {
    const Eigen::Vector3f& p = read.points_sensor[i];
    const double rel = std::fmod(std::atan2(p.x(), -p.y()) - scan.timing.azimuth_start + 6 * M_PI, 2 * M_PI);
    if (i > 0) {
      ASSERT_LE(read.ring[i - 1], read.ring[i]) << "ring-major order, point " << i;
      if (read.ring[i] == read.ring[i - 1]) {
        ASSERT_GE(rel, previous - 1e-6) << "azimuth order inside ring " << int(read.ring[i]) << ", point " << i;
      }
    }
    previous = rel;
    EXPECT_GT((p - Eigen::Vector3f(0, 0, -kHdl32BaseToFire)).norm(), 1.0f) << "only ranges over 1 m";
  }
}

TEST_F(SimulatedData, PngDecodesToExactlyTheBin) {
  const sim::Traversal& trav = traversal(1);
  const Timestamp stamp = trav.scans()[5].stamp_us;
  const std::string base = (folder(1) / "velodyne_left" / std::to_string(stamp)).string();
  const VelodyneRaw raw = read_velodyne_raw_png(base + ".png");
  EXPECT_EQ(raw.columns(), static_cast<std::size_t>(trav.scans()[5].columns));
  ASSERT_GT(raw.columns(), 1000u) << "the test preset keeps every firing (~1,085 per turn)";
  EXPECT_EQ(raw.column_stamps_us.front(), stamp) << "a scan's stamp is its first column";
  for (std::size_t c = 1; c < raw.columns(); ++c) {
    ASSERT_GT(raw.column_stamps_us[c], raw.column_stamps_us[c - 1]);
    ASSERT_NEAR(raw.column_stamps_us[c] - raw.column_stamps_us[c - 1], 46, 1) << "46.08 µs per firing";
  }
  const VelodyneScan from_png = hdl32_scan_from_raw(raw);
  const VelodyneScan from_bin = read_velodyne_bin(base + ".bin");
  ASSERT_EQ(from_png.size(), from_bin.size());
  for (std::size_t i = 0; i < from_bin.size(); ++i) {
    ASSERT_EQ(from_png.points_sensor[i], from_bin.points_sensor[i]) << "point " << i;
    ASSERT_EQ(from_png.intensity[i], from_bin.intensity[i]) << "point " << i;
  }
}

TEST_F(SimulatedData, ScanStampsAre20HzAndConsistent) {
  for (int t = 0; t < 2; ++t) {
    const std::vector<FrameStamp> frames = read_timestamps((folder(t) / "velodyne_left.timestamps").string());
    const Trajectory truth = read_tum((folder(t) / "truth/poses_velodyne.tum").string());
    ASSERT_EQ(frames.size(), traversal(t).scans().size());
    ASSERT_EQ(frames.size(), truth.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(frames[i].stamp_us, truth.poses()[i].stamp_us);
      EXPECT_TRUE(fs::exists(folder(t) / "velodyne_left" / (std::to_string(frames[i].stamp_us) + ".bin")));
      if (i > 0) {
        const Timestamp dt = frames[i].stamp_us - frames[i - 1].stamp_us;
        EXPECT_GE(dt, 49500);
        EXPECT_LE(dt, 50500);
      }
    }
  }
}

TEST_F(SimulatedData, LabelsAndTruthFollowTheBin) {
  const sim::Traversal& trav = traversal(0);
  std::size_t points = 0, same = 0, moving_vehicle = 0, moving_as_static_id = 0, moving_as_moving_id = 0;
  for (std::size_t k = 0; k < trav.scans().size(); k += 6) {
    const std::string stamp = std::to_string(trav.scans()[k].stamp_us);
    const VelodyneScan scan = read_velodyne_bin((folder(0) / "velodyne_left" / (stamp + ".bin")).string());
    const std::vector<std::uint32_t> labels = read_labels((folder(0) / "velodyne_left_labels" / (stamp + ".label")).string(), scan.size());
    const std::vector<test::TruthPoint> truth = test::read_truth(folder(0) / "truth/velodyne_left" / (stamp + ".truth"));
    ASSERT_EQ(truth.size(), scan.size());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      ASSERT_LE(truth[i].cls, 2);
      const std::uint32_t label = labels[i];
      EXPECT_EQ(instance_of(label), 0u);
      ++points;
      same += semantic_of(label) == static_cast<std::uint32_t>(truth[i].id);
      if (truth[i].id == 252) {
        ++moving_vehicle;
        moving_as_static_id += semantic_of(label) == 10;
        moving_as_moving_id += semantic_of(label) == 252;
        EXPECT_EQ(truth[i].cls, 2) << "moving ids are dynamic";
      }
      if (truth[i].id >= 40 && truth[i].id < 100) {
        EXPECT_EQ(truth[i].cls, 0) << "id " << truth[i].id;
      }
    }
  }
  EXPECT_GT(static_cast<double>(same) / points, 0.9) << "labels are mostly right";
  EXPECT_LT(static_cast<double>(same) / points, 0.999) << "but not perfect";
  ASSERT_GT(moving_vehicle, 100u) << "traffic is seen";
  const double as_vehicle = static_cast<double>(moving_as_static_id + moving_as_moving_id);
  EXPECT_GT(moving_as_static_id / as_vehicle, 0.85) << "moving cars are mostly labelled car (10), not moving-car (252)";
  EXPECT_GT(moving_as_moving_id, 0u);
  EXPECT_GT(1.0 - as_vehicle / moving_vehicle, 0.03) << "some vehicle points bleed into other classes";
  EXPECT_LT(1.0 - as_vehicle / moving_vehicle, 0.5);
}

TEST_F(SimulatedData, InsPosesGiveTheTrueVelodynePoses) {
  const std::string header = test::first_line(folder(0) / "gps/ins.csv");
  EXPECT_EQ(header, sim::kInsHeader);
  const InsLog reference = read_ins_csv((folder(0) / "gps/ins.csv").string());
  const WorldFrame world = world_frame_from_ins(reference);
  std::ifstream in(dir() / "world_frame.json");
  const nlohmann::json wf = nlohmann::json::parse(in);
  EXPECT_EQ(world.origin_stamp_us, wf["stamp_us"].get<Timestamp>());
  EXPECT_NEAR(world.origin_ned.x(), wf["northing"].get<double>(), 1e-9);
  EXPECT_NEAR(world.origin_rpy.z(), wf["yaw"].get<double>(), 1e-12);
  const Extrinsics ext = sdk_extrinsics();
  for (int t = 0; t < 2; ++t) {
    const InsLog log = read_ins_csv((folder(t) / "gps/ins.csv").string());
    EXPECT_EQ(log.not_good, 0u) << "2.5 s traversals have no bad spans";
    for (std::size_t i = 1; i < log.records.size(); ++i) {
      EXPECT_NEAR(log.records[i].stamp_us - log.records[i - 1].stamp_us, 20000, 400) << "50 Hz";
    }
    EXPECT_EQ(test::first_line(folder(t) / "gps/ins.csv", 1).substr(0, 1), "0") << "zero-padded 19-char stamps";
    EXPECT_EQ(test::first_line(folder(t) / "gps/ins.csv", 1).find(','), 19u);
    const Trajectory ins = ins_trajectory(log, world);
    const Trajectory truth = read_tum((folder(t) / "truth/poses_velodyne.tum").string());
    double worst = 0, worst_angle = 0;
    for (const StampedPose& p : truth.poses()) {
      Eigen::Isometry3d T_world_ins;
      ASSERT_TRUE(ins.at(p.stamp_us, &T_world_ins));
      const Eigen::Isometry3d T_world_velo = T_world_ins * ext.T_ins_velo();
      worst = std::max(worst, (T_world_velo.translation() - p.T_world_body.translation()).norm());
      worst_angle = std::max(worst_angle, Eigen::AngleAxisd(T_world_velo.linear().transpose() * p.T_world_body.linear()).angle());
    }
    EXPECT_LT(worst, 1.5) << "INS noise and drift are sub-metre here";
    EXPECT_GT(worst, 0.001) << "but present";
    EXPECT_LT(worst_angle, 0.02);
  }
}

TEST_F(SimulatedData, GpsIsFiveHertzWithMetreLevelError) {
  EXPECT_EQ(test::first_line(folder(0) / "gps/gps.csv"), sim::kGpsHeader);
  const std::vector<GpsRecord> gps = read_gps_csv((folder(0) / "gps/gps.csv").string());
  const InsLog log = read_ins_csv((folder(0) / "gps/ins.csv").string());
  ASSERT_GT(gps.size(), 10u);
  double sum_sq = 0;
  for (std::size_t i = 0; i < gps.size(); ++i) {
    if (i > 0) {
      EXPECT_NEAR(gps[i].stamp_us - gps[i - 1].stamp_us, 200000, 2000);
    }
    const Eigen::Isometry3d T = traversal(0).town().T_utm_local * traversal(0).T_local_stereo_at(gps[i].stamp_us) *
                                sim::T_stereo("ins");
    sum_sq += (Eigen::Vector2d(gps[i].northing, gps[i].easting) - T.translation().head<2>()).squaredNorm();
  }
  const double rms = std::sqrt(sum_sq / gps.size());
  EXPECT_GT(rms, 0.2);
  EXPECT_LT(rms, 5.0);
}

TEST_F(SimulatedData, RadarOdometryChainsToTheTrueRadarPoses) {
  EXPECT_EQ(test::first_line(folder(0) / "gt/radar_odometry.csv"), sim::kRadarOdometryHeader);
  const std::vector<RadarOdometryRecord> rows = read_radar_odometry_csv((folder(0) / "gt/radar_odometry.csv").string());
  ASSERT_GE(rows.size(), 8u);
  const std::vector<FrameStamp> sweeps = read_timestamps((folder(0) / "radar.timestamps").string());
  ASSERT_EQ(sweeps.size(), rows.size() + 1);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].source_radar_stamp_us, sweeps[i + 1].stamp_us);
    EXPECT_NEAR(rows[i].source_stamp_us - rows[i].source_radar_stamp_us, 126000, 2500) << "pose time ≈ mid-sweep";
    EXPECT_NEAR(sweeps[i + 1].stamp_us - sweeps[i].stamp_us, 251900, 2000) << "4 Hz";
  }
  const Trajectory chain = chain_radar_odometry(rows);
  const sim::Traversal& trav = traversal(0);
  const Eigen::Isometry3d T_stereo_radar = sim::T_stereo("radar");
  const Eigen::Isometry3d T0 = trav.T_local_stereo_at(rows.front().destination_stamp_us) * T_stereo_radar;
  double travelled = 0;
  for (const StampedPose& p : chain.poses()) {
    const Pose2 truth = to_pose2(T0.inverse() * trav.T_local_stereo_at(p.stamp_us) * T_stereo_radar);
    const Pose2 est = to_pose2(p.T_world_body);
    EXPECT_NEAR(est.x, truth.x, 0.05);
    EXPECT_NEAR(est.y, truth.y, 0.05);
    EXPECT_NEAR(wrap_angle(est.yaw - truth.yaw), 0.0, 0.005);
    travelled = std::hypot(truth.x, truth.y);
  }
  EXPECT_GT(travelled, 8.0) << "the vehicle moved";
}

TEST_F(SimulatedData, ExtrinsicsAreTheSdkFiles) {
  for (const char* name : {"velodyne_left", "velodyne_right", "radar", "ins", "stereo"}) {
    const Eigen::Isometry3d ours = read_extrinsics((folder(0) / "extrinsics" / (std::string(name) + ".txt")).string());
    const Eigen::Isometry3d sdk = read_extrinsics(test::shared_data("robotcar_sdk_extrinsics/extrinsics/" + std::string(name) + ".txt").string());
    EXPECT_TRUE(ours.isApprox(sdk, 1e-12)) << name;
  }
}

TEST_F(SimulatedData, StatisticsLikeTheRealSample) {
  const VelodyneScan real = read_velodyne_bin(
      test::shared_data("oxford_radar_robotcar_2019-01-10-14-36-48-partial/velodyne_left/1547131046710002.bin").string());
  const sim::Traversal& trav = traversal(0);
  std::vector<float> ground_z;
  double points = 0, intensity = 0;
  int scans = 0;
  for (std::size_t k = 0; k < trav.scans().size(); k += 4, ++scans) {
    const std::string stamp = std::to_string(trav.scans()[k].stamp_us);
    const VelodyneScan scan = read_velodyne_bin((folder(0) / "velodyne_left" / (stamp + ".bin")).string());
    const std::vector<test::TruthPoint> truth = test::read_truth(folder(0) / "truth/velodyne_left" / (stamp + ".truth"));
    points += scan.size();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      intensity += scan.intensity[i];
      const int id = truth[i].id;
      if ((id == 40 || id == 44 || id == 48 || id == 60 || id == 72) && scan.points_sensor[i].head<2>().norm() < 15.0f) {
        ground_z.push_back(scan.points_sensor[i].z());
      }
    }
  }
  const double per_scan = points / scans;
  EXPECT_GT(per_scan, 15000);
  EXPECT_LT(per_scan, 30000);
  EXPECT_NEAR(per_scan / real.size(), 1.0, 0.35) << "real: " << real.size() << " points, simulated: " << per_scan;
  EXPECT_GT(intensity / points, 8.0);
  EXPECT_LT(intensity / points, 30.0) << "the real sample averages ~16";
  std::sort(ground_z.begin(), ground_z.end());
  const float median = ground_z[ground_z.size() / 2];
  EXPECT_GT(median, 1.5f) << "ground below the sensor (z down)";
  EXPECT_LT(median, 2.4f);
  EXPECT_GT(ground_z[ground_z.size() / 20], 1.2f);
  EXPECT_LT(ground_z[ground_z.size() * 19 / 20], 2.7f);
}

TEST_F(SimulatedData, ParkedCarsChangeBetweenDaysWhileStaticStructureDoesNot) {
  const test::ClassVoxels day0 = test::world_voxels(folder(0)), day1 = test::world_voxels(folder(1));
  const double static_changed = test::unmatched_share(day1.static_structure, day0.static_structure, day0.seen, day1.seen);
  const double parked_changed = test::unmatched_share(day1.semi_static, day0.semi_static, day0.seen, day1.seen);
  std::cout << "unmatched voxels day 1 vs day 0: static " << static_changed << ", parked " << parked_changed << "\n";
  EXPECT_LT(static_changed, 0.05) << "static structure stays";
  EXPECT_GT(parked_changed, 0.25) << "parked cars move between days";
  // And in the world model: long-stay vehicles stand still, the others are re-drawn.
  const auto& p0 = traversal(0).parked();
  const auto& p1 = traversal(1).parked();
  int long_stay_same = 0, long_stay = 0;
  for (const auto& a : p0) {
    for (const auto& b : p1) {
      if (a.bay == b.bay && a.long_stay) {
        ++long_stay;
        long_stay_same += (a.centre - b.centre).norm() < 1e-12;
      }
    }
  }
  EXPECT_GT(long_stay, 0);
  EXPECT_EQ(long_stay_same, long_stay);
}

}  // namespace
}  // namespace steadymap
