#include "toy_scenario.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>
#include <unistd.h>

#include "test_util.h"

namespace steadymap::test {

namespace {

/// A scratch folder for this process, removed when the process ends (ctest runs the tests of
/// this binary as parallel processes, so each needs its own).
struct ProcessScratch {
  std::filesystem::path dir = scratch_dir("localizer_toy_world_" + std::to_string(::getpid()));
  ~ProcessScratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

}  // namespace

const ToyScenario& toy_scenario() {
  static const ProcessScratch scratch;
  static const ToyScenario scenario = [] {
    ToyScenario s;
    s.world = make_toy_world();
    s.archive = (scratch.dir / "toy.h5").string();
    write_toy_archive(s.world, s.archive);
    s.drive = toy_drive(s.world);
    s.odometry = drifting_odometry(s.drive);
    for (std::size_t k = 0; k < s.drive.size(); ++k) s.scans.push_back(simulate_scan(s.world, s.drive[k], 100 + k));
    return s;
  }();
  return scenario;
}

std::vector<RunStep> run_along_drive(NdtMcl* mcl, std::size_t first, std::size_t last,
                                     const std::function<std::size_t(std::size_t)>& truth_index) {
  const ToyScenario& s = toy_scenario();
  std::vector<RunStep> steps;
  for (std::size_t k = first; k < last; ++k) {
    const std::size_t j = truth_index ? truth_index(k) : k;
    if (k > first) mcl->predict(s.odometry[j - 1]);  // the motion of the (possibly carried) vehicle
    RunStep step;
    step.k = k;
    step.result = mcl->update(s.scans[j]);
    step.truth = to_pose2(s.drive[j]);
    steps.push_back(step);
  }
  return steps;
}

double rmse(const std::vector<RunStep>& steps, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < steps.size(); ++i) sum += steps[i].position_error() * steps[i].position_error();
  return std::sqrt(sum / static_cast<double>(steps.size() - from));
}

}  // namespace steadymap::test

namespace steadymap::test {
namespace {

// Known answers of the fixture the localizer tests stand on: 4 × 40 m straights and 4 quarter
// turns of radius 5 m = 191.42 m, a pose every 0.5 m → 383 poses; the odometry is 2 % long.
TEST(ToyScenario, DriveOdometryAndScansAreTheDocumentedOnes) {
  const ToyScenario& s = toy_scenario();
  ASSERT_EQ(s.drive.size(), 383u);
  ASSERT_EQ(s.odometry.size(), 382u);
  ASSERT_EQ(s.scans.size(), 383u);
  EXPECT_NEAR((s.drive.front().translation() - Eigen::Vector3d(21.0, 26.0, -s.world.sensor_height)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.odometry[0].translation().norm(), 0.5 * 1.02, 1e-9);  // a straight: 0.5 m × (1 + 2 %)
  for (const auto& scan : s.scans) EXPECT_GT(scan.size(), 1000u);
}

}  // namespace
}  // namespace steadymap::test
