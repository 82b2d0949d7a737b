// The local refinement of the estimate (pose_refinement.h) on the toy world: from a pose 0.29 m
// and 0.6° off, the fit of the true scan returns to the true pose; corrections beyond the limits
// are refused; the result does not depend on the thread count; and in the filter it lowers the
// tracking error.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include <unistd.h>

#include "motion_model.h"
#include "pose_refinement.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/formats/io/archive.h"
#include "test_util.h"
#include "toy_scenario.h"
#include "toy_world.h"

namespace steadymap::internal {
namespace {

/// Scan k of the toy drive prepared as the filter prepares it, and the map around it.
struct Fixture {
  explicit Fixture(std::size_t k) : Fixture(test::toy_scenario().archive, test::toy_scenario().drive[k], test::toy_scenario().scans[k]) {}
  /// Scan `v` taken at T_world_vehicle, in the map `archive`.
  Fixture(const std::string& archive, const Eigen::Isometry3d& T_world_vehicle, const std::vector<Eigen::Vector3f>& v)
      : map(archive), truth(to_pose2(T_world_vehicle)) {
    const Eigen::Vector3d rpy = roll_pitch_yaw(T_world_vehicle.rotation());
    attitude = {T_world_vehicle.translation().z(), rpy[0], rpy[1]};
    map.prepare(Eigen::AlignedBox2d(Eigen::Vector2d(truth.x - 1, truth.y - 1), Eigen::Vector2d(truth.x + 1, truth.y + 1)));
    ScanNdtBuilder builder(map.voxel_size(), config.measurement.scan_min_points, config.measurement.scan_min_eigen_ratio);
    ScanNdtStats stats;
    const Eigen::Map<const Eigen::Matrix3Xf> pts(v.front().data(), 3, static_cast<Eigen::Index>(v.size()));
    scored = prepare_scan(builder.build(pts, config.measurement.max_scan_cells, &stats), attitude);
    points = prepare_points(builder.merged_means(config.refinement.scan_merge_factor, config.refinement.scan_min_points),
                            attitude, config.refinement.max_points);
  }
  RefinedPose refine(const Pose2& start, const RefinementConfig& rc, std::size_t threads, std::size_t parallel_from = 2000) const {
    const MeasurementModel fine(config.measurement, map, false);
    WorkerPool pool(threads);
    const Eigen::Matrix3d prior = Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.03 * 0.03).asDiagonal();
    return refine_pose(start, prior, points, scored, map, config.measurement, rc, fine, &pool, parallel_from);
  }
  NdtMclConfig config;
  NdtMapView map;
  Pose2 truth;
  SharedAttitude attitude;
  std::vector<PreparedScanCell> scored;
  std::vector<Eigen::Vector3d> points;
};

TEST(PoseRefinement, ReturnsToTheTruePoseFromAnOffsetStart) {
  const Fixture f(60);
  ASSERT_EQ(f.points.size(), f.config.refinement.max_points) << "the toy scans have more voxel means than the cap";
  const Pose2 start{f.truth.x + 0.25, f.truth.y - 0.15, wrap_angle(f.truth.yaw + 0.01)};
  const RefinedPose r = f.refine(start, f.config.refinement, 2);
  ASSERT_TRUE(r.accepted) << r.why;
  EXPECT_LT(std::hypot(r.pose.x - f.truth.x, r.pose.y - f.truth.y), 0.01);
  EXPECT_LT(std::abs(wrap_angle(r.pose.yaw - f.truth.yaw)), 0.001);
  EXPECT_GT(r.pairs, f.points.size() * 9 / 10);
}

// The odometry's z is 0.2 m too high, in the toy world, whose map holds walls only: a wall does
// not tell the height (its cells' z spread is cut by the cell), so the fit leaves z alone instead
// of pulling it to the cell centres, and still finds x, y.
TEST(PoseRefinement, LeavesTheHeightAloneWhereTheMapHasNoGround) {
  Fixture f(60);
  for (Eigen::Vector3d& p : f.points) p.z() += 0.2;
  for (PreparedScanCell& c : f.scored) c.az += 0.2;
  const Pose2 start{f.truth.x + 0.1, f.truth.y - 0.1, f.truth.yaw};
  const RefinedPose r = f.refine(start, f.config.refinement, 2);
  ASSERT_TRUE(r.accepted) << r.why;
  EXPECT_EQ(r.dz, 0.0);
  EXPECT_LT(std::hypot(r.pose.x - f.truth.x, r.pose.y - f.truth.y), 0.02);
}

// The same with a flat ground in the map and in the scan: the fit takes the height from it.
TEST(PoseRefinement, CorrectsTheHeightFromTheGround) {
  test::ToyWorld world = test::make_toy_world();
  world.ground = true;
  const std::filesystem::path dir = test::scratch_dir("pose_refinement_ground_" + std::to_string(::getpid()));
  const std::string archive = (dir / "ground.h5").string();
  test::write_toy_archive(world, archive);
  const Eigen::Isometry3d T = test::toy_scenario().drive[60];
  Fixture f(archive, T, test::simulate_scan(world, T, 7));
  for (Eigen::Vector3d& p : f.points) p.z() += 0.2;  // the odometry's z 0.2 m too low (z down)
  for (PreparedScanCell& c : f.scored) c.az += 0.2;
  const Pose2 start{f.truth.x + 0.1, f.truth.y - 0.1, f.truth.yaw};
  const RefinedPose r = f.refine(start, f.config.refinement, 2);
  ASSERT_TRUE(r.accepted) << r.why;
  EXPECT_NEAR(r.dz, -0.2, 0.02);
  EXPECT_LT(std::hypot(r.pose.x - f.truth.x, r.pose.y - f.truth.y), 0.02);
  // A height error beyond max_correction_z is corrected in steps of it.
  RefinementConfig small = f.config.refinement;
  small.max_correction_z = 0.05;
  const RefinedPose step = f.refine(start, small, 2);
  ASSERT_TRUE(step.accepted) << step.why;
  EXPECT_EQ(step.dz, -0.05);
  // The pool's blocks give the same bits for 1 and 3 threads, z included.
  const RefinedPose one = f.refine(start, f.config.refinement, 1, 0), three = f.refine(start, f.config.refinement, 3, 0);
  EXPECT_EQ(one.dz, three.dz);
  EXPECT_EQ(one.pose.x, three.pose.x);
  EXPECT_EQ(one.pose.yaw, three.pose.yaw);
  // Without the error, nothing to correct.
  const Fixture level(archive, T, test::simulate_scan(world, T, 7));
  const RefinedPose r0 = level.refine(start, level.config.refinement, 2);
  ASSERT_TRUE(r0.accepted) << r0.why;
  EXPECT_LT(std::abs(r0.dz), 0.01);
  // The ground alone (a search's z, x and y metres off): the horizontal scan cells against the
  // flat map cells in their columns give the height error back.
  ScanNdtBuilder builder(level.map.voxel_size(), level.config.measurement.scan_min_points,
                         level.config.measurement.scan_min_eigen_ratio);
  ScanNdtStats stats;
  const auto scan = test::simulate_scan(world, T, 7);
  const Eigen::Map<const Eigen::Matrix3Xf> pts(scan.front().data(), 3, static_cast<Eigen::Index>(scan.size()));
  std::vector<ScanCell> horizontal;
  for (const ScanCell& c : builder.build(pts, 0, &stats)) {
    if (c.horizontal) horizontal.push_back(c);
  }
  SharedAttitude high = level.attitude;
  high.z -= 0.4;  // 0.4 m too high (z down)
  NdtMapView wide(archive);
  wide.prepare(Eigen::AlignedBox2d(Eigen::Vector2d(f.truth.x - 30, f.truth.y - 30), Eigen::Vector2d(f.truth.x + 30, f.truth.y + 30)));
  const Pose2 off{f.truth.x + 3.0, f.truth.y - 2.0, wrap_angle(f.truth.yaw + 0.2)};
  const double dz = ground_height_offset(off, prepare_scan(horizontal, high), wide, 1.5);
  EXPECT_NEAR(dz, 0.4, 0.03);
  // Without ground in the map there is nothing to pair with.
  NdtMapView walls(test::toy_scenario().archive);
  walls.prepare(Eigen::AlignedBox2d(Eigen::Vector2d(f.truth.x - 30, f.truth.y - 30), Eigen::Vector2d(f.truth.x + 30, f.truth.y + 30)));
  EXPECT_TRUE(std::isnan(ground_height_offset(off, prepare_scan(horizontal, high), walls, 1.5)));
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
}

TEST(PoseRefinement, RefusesACorrectionBeyondTheLimits) {
  const Fixture f(60);
  RefinementConfig rc = f.config.refinement;
  rc.max_correction_xy = 0.1;  // the start is 0.36 m off
  const Pose2 start{f.truth.x + 0.3, f.truth.y - 0.2, f.truth.yaw};
  const RefinedPose r = f.refine(start, rc, 2);
  EXPECT_FALSE(r.accepted);
  EXPECT_STREQ(r.why, "correction beyond the limits");
  EXPECT_EQ(r.pose.x, start.x);
  EXPECT_EQ(r.pose.y, start.y);
}

TEST(PoseRefinement, RefusesAYawCorrectionBeyondTheLimit) {
  const Fixture f(60);
  RefinementConfig rc = f.config.refinement;
  rc.max_correction_yaw = 0.005;  // the start is 0.01 rad off
  const RefinedPose r = f.refine({f.truth.x, f.truth.y, wrap_angle(f.truth.yaw + 0.01)}, rc, 2);
  EXPECT_FALSE(r.accepted);
  EXPECT_STREQ(r.why, "correction beyond the limits");
}

TEST(PoseRefinement, AScanWithoutMapPartnersIsRejected) {
  const Fixture f(60);
  const Pose2 start{f.truth.x + 500.0, f.truth.y, f.truth.yaw};  // far outside the prepared map
  const RefinedPose r = f.refine(start, f.config.refinement, 2);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.pairs, 0u);
  EXPECT_STREQ(r.why, "no scan point pairs with the map");
  EXPECT_EQ(r.pose.x, start.x);
}

// The pool path (parallel_from 0) with 1 and 3 threads and the caller's thread alone agree bit for bit.
TEST(PoseRefinement, SameResultForAnyThreadCount) {
  const Fixture f(120);
  const Pose2 start{f.truth.x - 0.2, f.truth.y + 0.25, wrap_angle(f.truth.yaw - 0.015)};
  ASSERT_GT(f.points.size(), 128u) << "fewer points than one block: nothing to split";
  const RefinedPose one = f.refine(start, f.config.refinement, 1, 0), three = f.refine(start, f.config.refinement, 3, 0);
  const RefinedPose inline_run = f.refine(start, f.config.refinement, 3);
  EXPECT_TRUE(one.accepted);
  EXPECT_EQ(one.pose.x, inline_run.pose.x);
  EXPECT_EQ(one.pose.y, inline_run.pose.y);
  EXPECT_EQ(one.pose.yaw, inline_run.pose.yaw);
  EXPECT_EQ(one.pose.x, three.pose.x);
  EXPECT_EQ(one.pose.y, three.pose.y);
  EXPECT_EQ(one.pose.yaw, three.pose.yaw);
  EXPECT_EQ(one.pairs, three.pairs);
}

// A corridor: two walls parallel to x (y = 6.1 and 13.9 m, x in [5, 45] m) and nothing else. The
// scan constrains y and yaw but not x, so from a start 0.5 m ahead and 5 cm aside the fit must
// return across the corridor and stay where the prior (the cloud) puts it along it.
// Measured: y back to 0.4 mm, x 1.8 cm from the start.
TEST(PoseRefinement, DirectionsTheScanDoesNotConstrainStayAtThePrior) {
  const auto dir = test::scratch_dir("refinement_corridor_" + std::to_string(::getpid()));
  const std::string path = (dir / "corridor.h5").string();
  ArchiveMetadata m;
  std::vector<Eigen::Vector3d> wall_points;
  for (double wall_y : {6.1, 13.9}) {
    for (double x = 5.0; x <= 45.0; x += 0.1) {
      for (double z = -1.0; z <= 2.0; z += 0.1) wall_points.emplace_back(x, wall_y + 0.02 * std::sin(7.0 * x + 3.0 * z), z);
    }
  }
  std::map<std::tuple<int, int, int>, std::pair<CellKey, PointBatch>> cells;
  for (const Eigen::Vector3d& p : wall_points) {
    const CellKey k = cell_key_of(p, m.voxel_size);
    auto it = cells.try_emplace({k.x, k.y, k.z}, k, PointBatch(cell_center(k, m.voxel_size))).first;
    it->second.second.add(p);
  }
  Submap submap{TileKey{0, 0, 0}, {}, {}};
  for (auto& [key, entry] : cells) {
    NdtCell cell;
    merge_statistics(&cell, entry.second.n(), entry.second.mean_offset(), entry.second.scatter());
    cell.log_odds = 5.0f;
    ASSERT_EQ(m.tiling.tile_of_cell(entry.first, m.voxel_size), submap.key);
    submap.keys.push_back(entry.first);
    submap.cells.push_back(cell);
  }
  write_archive(path, m, {submap});
  NdtMapView map(path);
  map.prepare(Eigen::AlignedBox2d(Eigen::Vector2d(20, 5), Eigen::Vector2d(30, 15)));
  std::filesystem::remove_all(dir);
  // The scan from (25, 10, yaw 0): the walls within 15 m along x, in the vehicle frame.
  const Pose2 truth{25.0, 10.0, 0.0};
  std::vector<Eigen::Vector3f> scan;
  for (const Eigen::Vector3d& p : wall_points) {
    if (std::abs(p.x() - truth.x) <= 15.0) scan.emplace_back((p - Eigen::Vector3d(truth.x, truth.y, 0.0)).cast<float>());
  }
  const NdtMclConfig config;
  ScanNdtBuilder builder(map.voxel_size(), config.measurement.scan_min_points, config.measurement.scan_min_eigen_ratio);
  ScanNdtStats stats;
  const Eigen::Map<const Eigen::Matrix3Xf> pts(scan.front().data(), 3, static_cast<Eigen::Index>(scan.size()));
  const SharedAttitude level{0.0, 0.0, 0.0};
  const auto scored = prepare_scan(builder.build(pts, config.measurement.max_scan_cells, &stats), level);
  const auto points = prepare_points(builder.merged_means(config.refinement.scan_merge_factor, config.refinement.scan_min_points),
                                     level, config.refinement.max_points);
  const MeasurementModel fine(config.measurement, map, false);
  WorkerPool pool(1);
  const Eigen::Matrix3d prior = Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.03 * 0.03).asDiagonal();
  const Pose2 start{truth.x + 0.5, truth.y + 0.05, 0.0};
  const RefinedPose r = refine_pose(start, prior, points, scored, map, config.measurement, config.refinement, fine, &pool);
  ASSERT_TRUE(r.accepted) << r.why;
  EXPECT_NEAR(r.pose.y, truth.y, 0.01);       // across the corridor: back to the truth
  // Along it: where the prior put it, up to the pull of the cells' own extent along the wall
  // (NDT's discretisation; measured 1.8 cm), not back at the truth 0.5 m away.
  EXPECT_NEAR(r.pose.x, start.x, 0.03);
  EXPECT_NEAR(r.pose.yaw, truth.yaw, 0.001);
}

// The whole filter on the toy drive from a Gaussian start, with and without the refinement
// (seed 1, 500 particles). Measured: ATE RMSE after 10 updates 0.114 m without, 0.009 m with
// (285 of 383 estimates refined; the others had too few matching scan cells).
TEST(PoseRefinement, LowersTheTrackingErrorOfTheFilter) {
  const auto& s = test::toy_scenario();
  double ate[2] = {0, 0};
  for (int refine = 0; refine < 2; ++refine) {
    NdtMclConfig c;
    c.seed = 1;
    c.refinement.enabled = refine == 1;
    NdtMcl mcl(c, s.archive);
    mcl.initialize_gaussian(s.drive[0], GaussianInit{0.3, 0.03});
    const auto steps = test::run_along_drive(&mcl, 0, s.drive.size());
    ate[refine] = test::rmse(steps, 10);
    std::size_t refined = 0;
    for (const auto& st : steps) refined += st.result.refined;
    if (refine == 0) {
      EXPECT_EQ(refined, 0u);
    } else {
      EXPECT_GT(refined, steps.size() * 2 / 3);  // not while the scans match poorly (the drive's sparse stretches)
    }
  }
  EXPECT_LT(ate[1], 0.5 * ate[0]);
  EXPECT_LT(ate[1], 0.05);
}

}  // namespace
}  // namespace steadymap::internal
