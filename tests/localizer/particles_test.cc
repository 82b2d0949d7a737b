// Known answers for the particle set: normalisation, ESS, systematic resampling, the circular
// mean, and the counter-based random streams.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "particles.h"
#include "rng.h"

namespace steadymap::internal {
namespace {

TEST(Particles, NormalisationGivesWeightsAndEss) {
  Particles p;
  p.resize(3);
  p.log_w = {0.0, std::log(2.0), -std::numeric_limits<double>::infinity()};
  const double ess = normalise_weights(&p);
  EXPECT_NEAR(p.w[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(p.w[1], 2.0 / 3.0, 1e-12);
  EXPECT_EQ(p.w[2], 0.0);
  EXPECT_NEAR(ess, 1.0 / (1.0 / 9.0 + 4.0 / 9.0), 1e-12);
  EXPECT_NEAR(std::exp(p.log_w[1]), 2.0 / 3.0, 1e-12);
}

TEST(Particles, AllWeightsInvalidBecomeUniform) {
  Particles p;
  p.resize(4);
  p.log_w.assign(4, -std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(normalise_weights(&p), 4.0);
  for (double w : p.w) EXPECT_DOUBLE_EQ(w, 0.25);
}

TEST(Particles, SystematicResamplingToAnotherCount) {
  // Shrink: a comb of 2 teeth at 0.25, 0.75 over the cumulative weights 0.1, 0.3, 1.0.
  EXPECT_EQ(systematic_resample({0.1, 0.2, 0.7}, 0.5, 2), (std::vector<std::size_t>{1, 2}));
  // Grow: 6 teeth at (0.5 + i) / 6 = 0.083, 0.25, 0.417, 0.583, 0.75, 0.917.
  EXPECT_EQ(systematic_resample({0.1, 0.2, 0.7}, 0.5, 6), (std::vector<std::size_t>{0, 1, 2, 2, 2, 2}));
  EXPECT_TRUE(systematic_resample({}, 0.5, 4).empty());
}

TEST(Particles, SystematicResamplingPicksTheCombTeeth) {
  // Comb at (0.5 + i) / 3 = 0.167, 0.5, 0.833 over the cumulative weights 0.1, 0.3, 1.0.
  EXPECT_EQ(systematic_resample({0.1, 0.2, 0.7}, 0.5), (std::vector<std::size_t>{1, 2, 2}));
  // u0 = 0: the first tooth at 0 takes the first particle with weight.
  EXPECT_EQ(systematic_resample({0.0, 0.5, 0.5}, 0.0), (std::vector<std::size_t>{1, 1, 2}));
  Particles p;
  p.resize(3);
  p.x = {1, 2, 3};
  apply_resampling({1, 2, 2}, &p);
  EXPECT_EQ(p.x, (std::vector<double>{2, 3, 3}));
  EXPECT_DOUBLE_EQ(p.w[0], 1.0 / 3.0);
}

TEST(Particles, CircularMeanAcrossMinusPiPi) {
  Particles p;
  p.resize(2);
  p.x = {1.0, 3.0};
  p.yaw = {M_PI - 0.1, -M_PI + 0.1};
  Pose2 mean;
  Eigen::Matrix3d cov;
  weighted_estimate(p, &mean, &cov);
  EXPECT_NEAR(std::abs(mean.yaw), M_PI, 1e-12);
  EXPECT_NEAR(mean.x, 2.0, 1e-12);
  EXPECT_NEAR(cov(2, 2), 0.01, 1e-12);  // deviations ±0.1 after wrapping, not ±(π − 0.1)
  EXPECT_NEAR(cov(0, 0), 1.0, 1e-12);
}

TEST(StreamRng, StreamsArePureFunctionsOfTheirCounters) {
  StreamRng a(7, RngPurpose::kMotion, 3, 11), b(7, RngPurpose::kMotion, 3, 11);
  StreamRng other_index(7, RngPurpose::kMotion, 4, 11), other_purpose(7, RngPurpose::kInit, 3, 11);
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, other_index.next());
  EXPECT_NE(first, other_purpose.next());
}

TEST(StreamRng, NormalsHaveUnitVariance) {
  double sum = 0, sum_sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    StreamRng rng(1, RngPurpose::kMotion, static_cast<std::uint64_t>(i), 0);
    const double v = rng.normal();
    sum += v;
    sum_sq += v * v;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.01);
  StreamRng u(1, RngPurpose::kInit, 0, 0);
  for (int i = 0; i < 1000; ++i) {
    const double v = u.uniform(-2.0, 3.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 3.0);
  }
}

}  // namespace
}  // namespace steadymap::internal
