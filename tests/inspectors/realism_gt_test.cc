// The ground-truth realism statistics against known answers: a circle driven with a heading bias
// (a drifting chain: closure and drift from the geometric sum), the circle's poses with a bounded
// position error differenced into rows (closure and drift = the error's change), white row noise
// against differenced white pose noise (jitter σ and lag-1 autocorrelation from their formulas), an
// exact alternating pattern, and the real full-traversal ground truth (CONVENTIONS §1.5.1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "steadymap/inspectors/realism_gt.h"
#include "test_util.h"

namespace steadymap {
namespace {

constexpr Timestamp kStart = 1547120000000000;
constexpr Timestamp kPeriod = 250000;

Eigen::Isometry3d pose(double x, double y, double yaw) { return to_isometry({x, y, yaw}); }

/// Rows that difference `poses` (pose k at kStart + k · kPeriod).
std::vector<RadarOdometryRecord> rows_of(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<RadarOdometryRecord> rows;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const Pose2 rel = to_pose2(poses[k - 1].inverse() * poses[k]);
    RadarOdometryRecord r;
    r.destination_stamp_us = kStart + static_cast<Timestamp>(k - 1) * kPeriod;
    r.source_stamp_us = r.destination_stamp_us + kPeriod;
    r.destination_radar_stamp_us = r.destination_stamp_us - 125000;
    r.source_radar_stamp_us = r.source_stamp_us - 125000;
    r.x = rel.x, r.y = rel.y, r.yaw = rel.yaw;
    rows.push_back(r);
  }
  return rows;
}

/// N + 1 poses round a circle of circumference N · step (pose N = pose 0), headings along it.
std::vector<Eigen::Isometry3d> circle(int n, double step) {
  const double radius = n * step / (2 * M_PI);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k <= n; ++k) {
    const double a = 2 * M_PI * k / n;
    poses.push_back(pose(radius * std::sin(a), radius * (1 - std::cos(a)), a));
  }
  return poses;
}

Trajectory trajectory_of(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<StampedPose> out;
  for (std::size_t k = 0; k < poses.size(); ++k) out.push_back({kStart + static_cast<Timestamp>(k) * kPeriod, poses[k]});
  return Trajectory(out);
}

TEST(GroundTruthRealism, AHeadingBiasOnACircleGivesTheGeometricClosure) {
  // Rows of 2 m, turning 2π/N + δ each: the chain's end lies |Σ_k 2 e^{ikφ}| = 2 |sin(Nφ/2) / sin(φ/2)|
  // from its start (φ = 2π/N + δ); the truth closes, so that is also the drift.
  const int n = 400;
  const double delta = 2e-4, phi = 2 * M_PI / n + delta;
  std::vector<Eigen::Isometry3d> biased{Eigen::Isometry3d::Identity()};
  for (int k = 0; k < n; ++k) biased.push_back(biased.back() * pose(2.0, 0.0, phi));
  const double expected = 2.0 * std::abs(std::sin(n * phi / 2) / std::sin(phi / 2));
  GroundTruthRealismConfig c;
  c.closes_fraction = 0.05;
  const GroundTruthRealism open = ground_truth_realism(rows_of(biased), Trajectory(), c);
  EXPECT_NEAR(open.length_m, 800.0, 1e-6);
  EXPECT_NEAR(open.end_to_start_m, expected, 1e-6);
  EXPECT_NEAR(expected, 10.06, 0.01);  // the bias adds 0.08 rad over the lap
  ASSERT_TRUE(open.closes);            // 10 m < 5 % of 800 m
  EXPECT_NEAR(open.closure_per_km, expected / 0.8, 1e-6);
  const GroundTruthRealism with_truth = ground_truth_realism(rows_of(biased), trajectory_of(circle(n, 2.0)), c);
  ASSERT_TRUE(with_truth.has_truth);
  EXPECT_TRUE(with_truth.closes);  // the true route closes
  EXPECT_NEAR(with_truth.drift_m, expected, 1e-6);
  EXPECT_NEAR(with_truth.drift_per_km, expected / 0.8, 1e-6);
  // Constant rows: no jitter.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(with_truth.jitter[k], 0.0, 1e-12);
  // At the default 1 % the chain does not close (10 m > 8 m) and gives no closure.
  const GroundTruthRealism strict = ground_truth_realism(rows_of(biased), Trajectory());
  EXPECT_FALSE(strict.closes);
  EXPECT_TRUE(std::isnan(strict.closure_m));
}

TEST(GroundTruthRealism, ABoundedErrorDifferencedClosesToTheErrorsChange) {
  // The circle's poses moved by e_k (world frame, |e| ≤ 0.5 m), differenced: chained, the end lies
  // |e_N − e_0| from the start, and started at the true first pose it ends |e_N − e_0| off the truth.
  const int n = 600;
  std::vector<Eigen::Isometry3d> truth = circle(n, 1.5), perturbed;
  std::vector<Eigen::Vector2d> e;
  for (int k = 0; k <= n; ++k) {
    e.emplace_back(0.5 * std::sin(0.37 * k), 0.3 * std::cos(0.11 * k));
    Eigen::Isometry3d T = truth[static_cast<std::size_t>(k)];
    T.translation().head<2>() += e.back();
    perturbed.push_back(T);
  }
  const double expected = (e.back() - e.front()).norm();
  const GroundTruthRealism g = ground_truth_realism(rows_of(perturbed), trajectory_of(truth));
  ASSERT_TRUE(g.closes);
  EXPECT_NEAR(g.closure_m, expected, 1e-6);
  EXPECT_NEAR(g.drift_m, expected, 1e-6);
  // After the best rigid fit the positions stay within about the error's RMS about its mean (0.41 m).
  EXPECT_GT(g.aligned_rmse_m, 0.3);
  EXPECT_LT(g.aligned_rmse_m, 0.45);
  EXPECT_LT(g.aligned_max_m, 0.8);
  EXPECT_NEAR(g.jitter.z(), 0.0, 1e-12);  // headings exact
}

TEST(GroundTruthRealism, WhiteRowNoiseAndDifferencedPoseNoiseHaveTheirKnownJitter) {
  // Straight rows of 1.5 m. Random walk: white noise σ on each row's x → about the 9-row mean the
  // residual has σ √(8/9) and lag-1 autocorrelation −1/8; the second difference / √6 gives σ.
  // Bounded: white noise σ_j on each pose's x, differenced → residual σ_j √(164/81), lag-1
  // autocorrelation −81/164, second difference / √6 gives σ_j √(10/3).
  const int n = 20000;
  const double sigma = 0.01;
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::Isometry3d> walk{Eigen::Isometry3d::Identity()}, bounded;
  for (int k = 0; k < n; ++k) walk.push_back(walk.back() * pose(1.5 + sigma * normal(gen), 0.0, 0.0));
  for (int k = 0; k <= n; ++k) bounded.push_back(pose(1.5 * k + sigma * normal(gen), 0.0, 0.0));
  const GroundTruthRealism w = ground_truth_realism(rows_of(walk), Trajectory());
  const GroundTruthRealism b = ground_truth_realism(rows_of(bounded), Trajectory());
  EXPECT_NEAR(w.jitter.x() / (sigma * std::sqrt(8.0 / 9.0)), 1.0, 0.04);
  EXPECT_NEAR(w.jitter_ac1.x(), -1.0 / 8.0, 0.03);
  EXPECT_NEAR(w.jitter_hf.x() / sigma, 1.0, 0.04);
  EXPECT_NEAR(b.jitter.x() / (sigma * std::sqrt(164.0 / 81.0)), 1.0, 0.04);
  EXPECT_NEAR(b.jitter_ac1.x(), -81.0 / 164.0, 0.03);
  EXPECT_NEAR(b.jitter_hf.x() / (sigma * std::sqrt(10.0 / 3.0)), 1.0, 0.04);
  EXPECT_NEAR(w.jitter.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.length_m, 1.5 * n, 6.0);  // the noise sums to σ √n = 1.4 m (1σ)
  EXPECT_FALSE(w.closes);  // a straight line does not close
  EXPECT_FALSE(w.has_truth);
  EXPECT_TRUE(std::isnan(w.drift_m));
}

TEST(GroundTruthRealism, AnAlternatingPatternGivesItsExactJitter) {
  // x rows 1.5 ± a alternately: about the 9-row mean every residual is ±8a/9 → robust σ = 1.4826 · 8a/9,
  // lag-1 autocorrelation → −1; second differences ±4a → 1.4826 · 4a / √6 (1000 rows: as many of
  // each sign, so the medians are 0).
  const double a = 0.004;
  std::vector<Eigen::Isometry3d> poses{Eigen::Isometry3d::Identity()};
  for (int k = 0; k < 1000; ++k) poses.push_back(poses.back() * pose(1.5 + (k % 2 ? a : -a), 0.0, 0.0));
  const GroundTruthRealism g = ground_truth_realism(rows_of(poses), Trajectory());
  EXPECT_NEAR(g.jitter.x(), 1.4826 * 8 * a / 9, 1e-9);
  EXPECT_NEAR(g.jitter_ac1.x(), -1.0, 0.005);
  EXPECT_NEAR(g.jitter_hf.x(), 1.4826 * 4 * a / std::sqrt(6.0), 1e-9);
}

TEST(GroundTruthRealism, RobustSigmaIgnoresOutliersAndNaN) {
  EXPECT_NEAR(robust_sigma({1, 2, 3, 4, 5, 1000, std::nan("")}), 1.4826 * 1.5, 1e-12);  // median 3.5, |dev| median 1.5
  EXPECT_TRUE(std::isnan(robust_sigma({})));
}

TEST(GroundTruthRealism, TheRealFullTraversalClosesItsLoop) {
  // The real full traversal (9.02 km, 8865 rows), measured 2026-12-25: ends 1.554 m from its start;
  // rows jitter 18.1 mm (x), 2.6 mm (y), 1.02 mrad (yaw) about their 9-row moving mean.
  const std::string csv =
      test::shared_data("oxford_radar_robotcar_2019-01-10-11-46-21_gt/gt/radar_odometry.csv").string();
  const GroundTruthRealism g = ground_truth_realism(read_radar_odometry_csv(csv), Trajectory());
  EXPECT_EQ(g.rows, 8865u);
  EXPECT_NEAR(g.length_m, 9025, 5);
  ASSERT_TRUE(g.closes);
  EXPECT_NEAR(g.closure_m, 1.554, 0.005);
  EXPECT_NEAR(g.closure_per_km, 0.172, 0.002);
  EXPECT_NEAR(g.jitter.x(), 0.0181, 0.0005);
  EXPECT_NEAR(g.jitter.y(), 0.0026, 0.0002);
  EXPECT_NEAR(g.jitter.z(), 0.00102, 0.00003);
}

TEST(GroundTruthRealism, ConfigIsChecked) {
  GroundTruthRealismConfig c;
  c.window = 8;
  EXPECT_NE(c.validate().find("window"), std::string::npos);
  EXPECT_THROW(ground_truth_realism({}, Trajectory(), c), std::invalid_argument);
}

}  // namespace
}  // namespace steadymap
