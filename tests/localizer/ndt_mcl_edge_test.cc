// Situations that must give a status and a message, not a crash: no initialisation, empty scans,
// scans with every point filtered, odometry gaps, positions outside the map, a bad config.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "steadymap/formats/core/error.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "toy_scenario.h"

namespace steadymap {
namespace {

using test::toy_scenario;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

NdtMclConfig small_config() {
  NdtMclConfig c;
  c.num_particles = 200;
  c.num_threads = 2;
  return c;
}

TEST(NdtMclEdges, UpdateAndPredictBeforeInitialisation) {
  NdtMcl mcl(small_config(), toy_scenario().archive);
  mcl.predict(toy_scenario().odometry[0]);
  const LocalizationResult r = mcl.update(toy_scenario().scans[0]);
  EXPECT_EQ(r.status, LocalizationStatus::kUninitialized);
  EXPECT_TRUE(contains(r.message, "before initialisation")) << r.message;
  EXPECT_EQ(std::string(to_string(r.status)), "uninitialized");
}

TEST(NdtMclEdges, EmptyScanAndFullyFilteredScanLeaveTheWeightsAlone) {
  const auto& s = toy_scenario();
  NdtMcl mcl(small_config(), s.archive);
  mcl.initialize_gaussian(s.drive[0]);
  mcl.update(s.scans[0]);
  const std::vector<double> weights = mcl.particle_weights();
  const std::size_t updates = mcl.estimate().updates;

  LocalizationResult r = mcl.update(std::vector<Eigen::Vector3f>{});
  EXPECT_TRUE(contains(r.message, "empty scan")) << r.message;
  EXPECT_EQ(mcl.particle_weights(), weights);
  EXPECT_EQ(r.updates, updates);

  // Points 5 m apart: no cell reaches 5 points. Plus non-finite points, which are counted.
  std::vector<Eigen::Vector3f> sparse;
  for (int i = 0; i < 50; ++i) sparse.emplace_back(5.0f * i, 3.0f, -1.0f);
  sparse.emplace_back(std::nanf(""), 0.0f, 0.0f);
  r = mcl.update(sparse);
  EXPECT_TRUE(contains(r.message, "no cell with >= 5 points")) << r.message;
  EXPECT_TRUE(contains(r.message, "1 non-finite")) << r.message;
  EXPECT_EQ(mcl.last_scan_stats().points_non_finite, 1u);
  EXPECT_EQ(mcl.particle_weights(), weights);
  EXPECT_EQ(r.status, LocalizationStatus::kTracking);
}

TEST(NdtMclEdges, OdometryGapsAreReportedAndEndInLostNotInACrash) {
  const auto& s = toy_scenario();
  NdtMcl mcl(small_config(), s.archive);
  mcl.initialize_gaussian(s.drive[0], GaussianInit{0.3, 0.03});
  test::run_along_drive(&mcl, 0, 10);
  const auto before = mcl.particle_states();

  Eigen::Isometry3d broken = Eigen::Isometry3d::Identity();
  broken.translation().y() = std::numeric_limits<double>::infinity();
  mcl.predict(broken);
  EXPECT_EQ(mcl.particle_states(), before);
  EXPECT_TRUE(contains(mcl.estimate().message, "not finite")) << mcl.estimate().message;

  // A 40 m jump the odometry reports as an increment: applied, flagged, and σ grows with it.
  mcl.predict(se3_from_xyzrpy(40.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(contains(mcl.estimate().message, "odometry gap")) << mcl.estimate().message;
  // The vehicle did not actually move: the scans stop matching and the filter says so (lost),
  // unless the widened cloud found the true pose again by itself.
  LocalizationResult r = mcl.estimate();
  for (int k = 0; k < 50 && r.status != LocalizationStatus::kLost; ++k) r = mcl.update(s.scans[9]);
  const double error = (r.T_world_vehicle.translation() - s.drive[9].translation()).head<2>().norm();
  std::printf("after the gap: %s, %.2f m from the truth\n", to_string(r.status), error);
  EXPECT_TRUE(r.status == LocalizationStatus::kLost || error < 0.5) << to_string(r.status) << ", error " << error << " m";
}

TEST(NdtMclEdges, OutsideTheMapGivesAStatusAndAMessage) {
  const auto& s = toy_scenario();
  NdtMclConfig config = small_config();
  config.status.max_initialising_updates = 5;
  NdtMcl mcl(config, s.archive);
  mcl.initialize_uniform(se3_from_xyzrpy(2000.0, -3000.0, -1.8, 0.0, 0.0, 0.0));
  LocalizationResult r;
  for (int k = 0; k < 6; ++k) r = mcl.update(s.scans[0]);
  EXPECT_TRUE(contains(r.message, "no map cells within 100 m")) << r.message;
  EXPECT_EQ(r.status, LocalizationStatus::kLost);
  EXPECT_EQ(r.match_fraction, 0.0);
  EXPECT_EQ(mcl.map().resident_cells(), 0u);
  // Beyond the range of cell keys (±629 km at 0.6 m): still no crash.
  NdtMcl far(config, s.archive);
  far.initialize_gaussian(se3_from_xyzrpy(1e9, 1e9, 0.0, 0.0, 0.0, 0.0));
  r = far.update(s.scans[0]);
  EXPECT_TRUE(std::isfinite(r.pose.x));
  EXPECT_EQ(r.status, LocalizationStatus::kInitializing);
}

TEST(NdtMclEdges, InvalidConfigNamesTheField) {
  NdtMclConfig config;
  config.num_particles = 0;
  try {
    NdtMcl mcl(config, toy_scenario().archive);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "num_particles: expected >= 1, found 0")) << e.what();
  }
  config = NdtMclConfig{};
  config.resampling.ess_fraction = 1.5;
  EXPECT_EQ(config.validate(), "resampling.ess_fraction: expected in [0, 1], found 1.5");
  EXPECT_EQ(NdtMclConfig{}.validate(), "");
}

TEST(NdtMclEdges, MissingArchiveIsAnInputError) {
  EXPECT_THROW(NdtMcl(NdtMclConfig{}, "/nonexistent/map.h5"), InputError);
}

}  // namespace
}  // namespace steadymap
