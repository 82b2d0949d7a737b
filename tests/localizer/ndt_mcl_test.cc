// End-to-end behaviour of NdtMcl on the toy world (toy_world.h): convergence from the paper's
// initialisation, tracking accuracy, the kidnapped vehicle, and independence of the thread count.
#include <gtest/gtest.h>

#include <cstdio>

#include "steadymap/localizer/ndt_mcl.h"
#include "toy_scenario.h"

namespace steadymap {
namespace {

using test::RunStep;
using test::toy_scenario;

/// Index of the first step with the given status, or steps.size().
std::size_t first_with(const std::vector<RunStep>& steps, LocalizationStatus status, std::size_t from = 0) {
  for (std::size_t i = from; i < steps.size(); ++i) {
    if (steps[i].result.status == status) return i;
  }
  return steps.size();
}

NdtMclConfig toy_config(std::size_t threads = 2) {
  NdtMclConfig c;  // defaults: 500 particles, Table II motion model, D2D score
  c.num_threads = threads;
  c.seed = 1;
  return c;
}

// The paper's start: uniform in ±20 m and [0, 2π) around the known first pose, searched with
// search_particles (5000) and tracked with 500. With seed 1 the filter tracks from update 27.
// Measured over seeds 1–12 (2026-12-14): all 12 tracking within 21–27 updates, ATE from 10
// updates later 0.008–0.011 m. (With 500 search particles, before: 10 of 12 within 18–46
// updates, 2 took 144 and 214.)
TEST(NdtMcl, ConvergesFromUniformInitialisationAndTracksTheDrive) {
  const auto& s = toy_scenario();
  NdtMcl mcl(toy_config(), s.archive);
  mcl.initialize_uniform(s.drive[0]);
  EXPECT_EQ(mcl.estimate().status, LocalizationStatus::kInitializing);
  const auto steps = test::run_along_drive(&mcl, 0, s.drive.size());
  const std::size_t converged = first_with(steps, LocalizationStatus::kTracking);
  ASSERT_LE(converged, 60u) << "not converged within 60 updates";
  EXPECT_LT(steps[converged].position_error(), 0.5);
  EXPECT_LT(steps[converged].yaw_error(), 0.05);
  // Tracking: from 10 updates after convergence to the end of the 191 m loop.
  const std::size_t from = converged + 10;
  double max_error = 0.0, max_yaw = 0.0;
  std::size_t tracking = 0;
  for (std::size_t i = from; i < steps.size(); ++i) {
    max_error = std::max(max_error, steps[i].position_error());
    max_yaw = std::max(max_yaw, steps[i].yaw_error());
    tracking += steps[i].result.status == LocalizationStatus::kTracking;
  }
  const double ate = test::rmse(steps, from);
  std::printf("converged after %zu updates; ATE RMSE %.3f m, max %.3f m, max yaw error %.4f rad\n", converged + 1, ate,
              max_error, max_yaw);
  EXPECT_LT(ate, 0.20);
  EXPECT_LT(max_error, 0.5);
  // The search ran with search_particles; tracking brought the cloud back to num_particles.
  EXPECT_EQ(steps[0].result.num_particles, toy_config().search_particles);
  EXPECT_EQ(steps[converged].result.num_particles, toy_config().num_particles);
  EXPECT_EQ(steps.back().result.num_particles, toy_config().num_particles);
  EXPECT_LT(max_yaw, 0.04);
  EXPECT_EQ(tracking, steps.size() - from);
}

TEST(NdtMcl, SameSeedGivesTheSameTrajectoryForAnyThreadCount) {
  const auto& s = toy_scenario();
  std::vector<std::vector<Eigen::Vector3d>> states;
  std::vector<std::vector<RunStep>> runs;
  for (std::size_t threads : {1, 2, 3}) {
    NdtMcl mcl(toy_config(threads), s.archive);
    mcl.initialize_uniform(s.drive[0]);
    runs.push_back(test::run_along_drive(&mcl, 0, 70));
    states.push_back(mcl.particle_states());
  }
  for (std::size_t t = 1; t < runs.size(); ++t) {
    EXPECT_EQ(states[t], states[0]) << "particles differ with " << t + 1 << " threads";
    for (std::size_t i = 0; i < runs[0].size(); ++i) {
      ASSERT_EQ(runs[t][i].result.pose.x, runs[0][i].result.pose.x) << "update " << i;
      ASSERT_EQ(runs[t][i].result.pose.y, runs[0][i].result.pose.y) << "update " << i;
      ASSERT_EQ(runs[t][i].result.pose.yaw, runs[0][i].result.pose.yaw) << "update " << i;
      ASSERT_EQ(runs[t][i].result.status, runs[0][i].result.status) << "update " << i;
    }
  }
  // A different seed gives a different trajectory (the seed is used).
  NdtMclConfig other = toy_config();
  other.seed = 2;
  NdtMcl mcl(other, s.archive);
  mcl.initialize_uniform(s.drive[0]);
  test::run_along_drive(&mcl, 0, 5);
  NdtMcl again(toy_config(), s.archive);
  again.initialize_uniform(s.drive[0]);
  test::run_along_drive(&again, 0, 5);
  EXPECT_NE(mcl.particle_states(), again.particle_states());
}

// Tracking from a Gaussian start, then at scan 30 the vehicle is carried 10 m ahead (20 scans)
// without odometry: the scans stop matching, the filter reports lost, re-seeds around its
// odometry-propagated estimate (±5 m, then ±10 m) and finds the vehicle again. Measured over
// seeds 1–12 (2026-12-14, commit 17d935c): lost at 59 (30 bad updates) for all; 10 tracking
// again at 111–121 within 0.01 m; seeds 5 and 7 accepted a wrong place 8.8 m off at update 85.
TEST(NdtMcl, KidnappedVehicleIsDetectedAndRecovered) {
  const auto& s = toy_scenario();
  NdtMcl mcl(toy_config(), s.archive);
  mcl.initialize_gaussian(s.drive[0], GaussianInit{0.3, 0.03});
  const std::size_t kidnap = 30, jump = 20;
  const auto steps = test::run_along_drive(&mcl, 0, s.drive.size() - jump,
                                           [&](std::size_t k) { return k < kidnap ? k : k + jump; });
  ASSERT_EQ(steps[kidnap - 1].result.status, LocalizationStatus::kTracking);
  EXPECT_LT(steps[kidnap - 1].position_error(), 0.3);
  const std::size_t lost = first_with(steps, LocalizationStatus::kLost, kidnap);
  const std::size_t recovered = first_with(steps, LocalizationStatus::kTracking, lost);
  std::printf("kidnapped at %zu: lost at %zu, recovered at %zu\n", kidnap, lost, recovered);
  EXPECT_LE(lost, kidnap + 45) << "the kidnapping was not noticed";
  ASSERT_LE(recovered, kidnap + 100) << "not recovered";
  EXPECT_LT(steps[recovered].position_error(), 0.5);
  EXPECT_LT(test::rmse(steps, recovered + 10), 0.25);
}

TEST(NdtMcl, NormalisedLogLikelihoodVariantTracks) {
  const auto& s = toy_scenario();
  NdtMclConfig config = toy_config();
  config.measurement.model = ScoreModel::kNormalizedLogLik;
  NdtMcl mcl(config, s.archive);
  mcl.initialize_gaussian(s.drive[0], GaussianInit{0.3, 0.03});
  const auto steps = test::run_along_drive(&mcl, 0, 150);
  const double ate = test::rmse(steps, 10);
  std::printf("log-likelihood variant: ATE RMSE %.3f m\n", ate);
  EXPECT_LT(ate, 0.25);
  EXPECT_EQ(steps.back().result.status, LocalizationStatus::kTracking);
}

}  // namespace
}  // namespace steadymap
