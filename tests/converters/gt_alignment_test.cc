// Ground-truth alignment: Ceres against the closed-form 2D Kabsch solution on synthetic pairs,
// robust losses with outliers, and the real sample aligned to its gps.csv.
#include <random>

#include "converters_test_util.h"
#include "steadymap/converters/ground_truth.h"

namespace steadymap {
namespace {

/// Pairs of a curved path in G, mapped to the world by `truth`, plus Gaussian noise (σ metres).
std::vector<AlignmentPair> synthetic_pairs(const Pose2& truth, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<AlignmentPair> pairs;
  for (int i = 0; i < 200; ++i) {
    const double s = 0.05 * i;
    const Eigen::Vector2d p_G(30 * std::sin(s), 12 * s);
    const double c = std::cos(truth.yaw), n = std::sin(truth.yaw);
    const Eigen::Vector2d p_w(c * p_G.x() - n * p_G.y() + truth.x + noise(rng),
                              n * p_G.x() + c * p_G.y() + truth.y + noise(rng));
    pairs.push_back({1000000 + 250000 * i, p_G, p_w, -1.5});
  }
  return pairs;
}

TEST(GtAlignment, CeresMatchesClosedFormAndRecoversTheTruth) {
  for (const Pose2 truth : {Pose2{-136.0, 64.6, 2.65}, Pose2{10, -5, -0.3}, Pose2{0, 0, 3.1}}) {
    const std::vector<AlignmentPair> pairs = synthetic_pairs(truth, 0.5, 7);
    const AlignmentResult ceres = fit_se2_ceres(pairs, AlignmentOptions{});
    const Pose2 closed = fit_se2_closed_form(pairs);
    EXPECT_TRUE(ceres.converged) << ceres.message;
    EXPECT_EQ(ceres.num_pairs, 200u);
    EXPECT_NEAR(ceres.T_world_G.x, closed.x, 1e-6);
    EXPECT_NEAR(ceres.T_world_G.y, closed.y, 1e-6);
    EXPECT_NEAR(wrap_angle(ceres.T_world_G.yaw - closed.yaw), 0.0, 1e-8);
    EXPECT_NEAR(ceres.T_world_G.x, truth.x, 0.2);
    EXPECT_NEAR(ceres.T_world_G.y, truth.y, 0.2);
    EXPECT_NEAR(wrap_angle(ceres.T_world_G.yaw - truth.yaw), 0.0, 0.01);
    EXPECT_NEAR(ceres.rmse_m, alignment_rmse(pairs, closed), 1e-9);
    EXPECT_NEAR(ceres.rmse_m, 0.5 * std::sqrt(2.0), 0.1);  // 2D noise of σ = 0.5 per axis
    EXPECT_NEAR(ceres.z_world_m, -1.5, 1e-12);
    EXPECT_GT(ceres.initial_rmse_m, ceres.rmse_m);
  }
}

TEST(GtAlignment, RobustLossResistsOutliers) {
  const Pose2 truth{5, 7, 1.0};
  std::vector<AlignmentPair> pairs = synthetic_pairs(truth, 0.2, 3);
  for (std::size_t i = 0; i < pairs.size(); i += 10) pairs[i].p_world += Eigen::Vector2d(40, -25);  // 10 % bad fixes
  const AlignmentResult plain = fit_se2_ceres(pairs, AlignmentOptions{});
  for (RobustLoss loss : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    AlignmentOptions options;
    options.loss = loss;
    options.loss_scale_m = 1.0;
    const AlignmentResult robust = fit_se2_ceres(pairs, options);
    EXPECT_TRUE(robust.converged);
    const double plain_error = std::hypot(plain.T_world_G.x - truth.x, plain.T_world_G.y - truth.y);
    const double robust_error = std::hypot(robust.T_world_G.x - truth.x, robust.T_world_G.y - truth.y);
    EXPECT_GT(plain_error, 2.0);
    EXPECT_LT(robust_error, (loss == RobustLoss::kCauchy ? 0.2 : 1.0)) << static_cast<int>(loss);
  }
}

TEST(GtAlignment, MatchingInterpolatesAndRespectsGapsAndWindow) {
  std::vector<StampedPose> gt;
  for (int i = 0; i <= 10; ++i) gt.push_back({1000000 * i, to_isometry(Pose2{static_cast<double>(i), 0, 0})});
  const Trajectory T_G(gt);
  const std::vector<StampedPosition> odo = {{500000, {0, 0, 0}}, {1500000, {10, 0, -2}}, {5500000, {50, 0, 0}}};
  AlignmentOptions options;
  std::vector<AlignmentPair> pairs = match_pairs(T_G, odo, options);
  ASSERT_EQ(pairs.size(), 1u);  // t = 1 s only: 0 s is before, 2…5 s span a 4 s gap, 6…10 s after
  EXPECT_EQ(pairs[0].stamp_us, 1000000);
  EXPECT_DOUBLE_EQ(pairs[0].p_world.x(), 5.0);
  EXPECT_DOUBLE_EQ(pairs[0].z_world, -1.0);
  options.max_gap_us = 5000000;
  EXPECT_EQ(match_pairs(T_G, odo, options).size(), 5u);
  options.from_us = 3000000;
  options.to_us = 4000000;
  EXPECT_EQ(match_pairs(T_G, odo, options).size(), 2u);
  EXPECT_INPUT_ERROR(fit_se2_ceres(pairs, AlignmentOptions{}), "expected at least 2 matched", "found 1");
  AlignmentOptions bad;
  bad.loss_scale_m = 0;
  EXPECT_INPUT_ERROR(fit_se2_ceres(synthetic_pairs(Pose2{}, 0, 1), bad), "loss_scale_m must be > 0");
}

TEST(GtAlignment, RealSampleAlignsToGpsWithinAFewMetres) {
  const Traversal traversal(test::robotcar_sample());
  const GroundTruthResult r = align_ground_truth(traversal, world_frame_of(traversal), PoseOptions{});
  EXPECT_EQ(r.odometry, PoseSource::kGps);  // the sample has no ins.csv
  EXPECT_EQ(r.world.utm_zone, "30U");
  EXPECT_EQ(r.world.source.rfind("gps ", 0), 0u);
  EXPECT_TRUE(r.alignment.converged) << r.alignment.message;
  EXPECT_EQ(r.alignment.num_pairs, 2250u);  // every GT pose lies within gps.csv's span
  EXPECT_GT(r.alignment.rmse_m, 0.5);       // consumer GPS
  EXPECT_LT(r.alignment.rmse_m, 5.0);
  EXPECT_GT(r.alignment.initial_rmse_m, 100.0);
  std::size_t not_good = 0;
  const auto gps = odometry_positions(traversal, PoseSource::kGps, r.world, r.extrinsics, &not_good);
  EXPECT_EQ(not_good, 0u);
  const Pose2 closed = fit_se2_closed_form(match_pairs(chain_radar_odometry(traversal.read_radar_odometry()), gps, {}));
  EXPECT_NEAR(r.alignment.T_world_G.y, closed.y, 1e-5);
  EXPECT_NEAR(r.alignment.T_world_G.x, closed.x, 1e-5);
  EXPECT_NEAR(r.alignment.T_world_G.yaw, closed.yaw, 1e-8);
  ASSERT_EQ(r.T_world_velo.size(), 65u);
  const double length = path_length(r.T_world_velo);
  EXPECT_GT(length, 40.0);  // ~45 m over the 12.2 s of scans
  EXPECT_LT(length, 50.0);
  // The whole partial traversal: ~3.1 km driven, ~670 m from start to end, every GT pose within
  // 6.5 m of the GPS after alignment (CONVENTIONS §1.5).
  const auto& radar = r.T_world_radar.poses();
  EXPECT_NEAR(path_length(r.T_world_radar), 3080.0, 150.0);
  EXPECT_NEAR((radar.back().T_world_body.translation() - radar.front().T_world_body.translation()).norm(), 667.0, 40.0);
  const std::vector<AlignmentPair> pairs = match_pairs(chain_radar_odometry(traversal.read_radar_odometry()), gps, {});
  const Eigen::Isometry3d T_world_G = r.alignment.T_world_G_3d();
  for (const AlignmentPair& p : pairs) {
    const Eigen::Vector3d q = T_world_G * Eigen::Vector3d(p.p_G.x(), p.p_G.y(), 0);
    ASSERT_LT((q.head<2>() - p.p_world).norm(), 6.5) << p.stamp_us;
  }
  // The mirrored-y reading of the odometry (the transpose some loaders use) fits far worse.
  std::vector<RadarOdometryRecord> mirrored = traversal.read_radar_odometry();
  for (RadarOdometryRecord& m : mirrored) {
    m.y = -m.y;
    m.yaw = -m.yaw;
  }
  const AlignmentResult worse = fit_se2_ceres(match_pairs(chain_radar_odometry(mirrored), gps, {}), {});
  EXPECT_GT(worse.rmse_m, 10 * r.alignment.rmse_m);
}

TEST(GtAlignment, ErrorsWithoutOdometryOrOverlap) {
  const Traversal gt_only(test::shared_data("oxford_radar_robotcar_2019-01-10-11-46-21_gt").string());
  EXPECT_INPUT_ERROR(align_ground_truth(gt_only, world_frame_of(gt_only), PoseOptions{}), "expected gps/ins.csv or gps/gps.csv");
  const Traversal sample(test::robotcar_sample());
  PoseOptions ins;
  ins.align_to = PoseSource::kIns;
  EXPECT_INPUT_ERROR(align_ground_truth(sample, world_frame_of(sample), ins), "gps/ins.csv", "cannot open INS file");
  EXPECT_INPUT_ERROR(parse_pose_source("radar", {PoseSource::kAuto, PoseSource::kIns, PoseSource::kGps}, "--odometry"), "expected 'auto', 'ins' or 'gps', found 'radar'");
}

// A Velodyne log may begin before the radar's first sweep or end after its last: align-gt gives
// poses to the scans within the ground truth's span and counts the others; strict callers (no
// counter) refuse naming the first stamp outside; no scan within the span is always an error.
TEST(GtAlignment, ScansOutsideTheGroundTruthsSpanGetNoPoseAndAreCounted) {
  const Trajectory radar({{1000, Eigen::Isometry3d::Identity()}, {2000, Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0))}}, "radar");
  std::size_t outside = 0;
  const Trajectory velo = velodyne_trajectory(radar, Eigen::Isometry3d::Identity(), {990, 1000, 1500, 2000, 2009}, &outside);
  EXPECT_EQ(outside, 2u);
  ASSERT_EQ(velo.size(), 3u);
  EXPECT_EQ(velo.poses()[1].stamp_us, 1500);
  EXPECT_NEAR(velo.poses()[1].T_world_body.translation().x(), 0.5, 1e-12);
  EXPECT_INPUT_ERROR(velodyne_trajectory(radar, Eigen::Isometry3d::Identity(), {1000, 2009}), "scan stamp 2009",
                     "outside the ground truth's span [1000, 2000]");
  outside = 0;
  EXPECT_INPUT_ERROR(velodyne_trajectory(radar, Eigen::Isometry3d::Identity(), {10, 3000}, &outside),
                     "none of the 2 scan stamps lies within the ground truth's span [1000, 2000]");
}

}  // namespace
}  // namespace steadymap
