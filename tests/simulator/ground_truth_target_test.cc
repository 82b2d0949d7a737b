// The simulated radar ground truth (CONVENTIONS §1.5.1; inspectors/realism_gt.h): the rows of the
// first traversal of worlds 1–3 of each preset, written by the simulator's nav model (no scans
// cast), their truth taken from the generator.
// - The model's own error (rows minus the true rows) has the jitter it was given: the second
//   difference of a differenced white pose jitter σ_j has σ √(10/3) σ_j per component.
// - Against the real full traversal: the high-frequency jitter of the moving rows in x and yaw
//   within ±50 % of the real one's, and the chained ground truth stays within a bounded error of
//   the truth: after the best rigid fit its RMSE is below the slow error's 2-D amplitude √2 σ
//   (the random walk of before was 1.69 m RMSE on the paper preset).
// Shown with a failure, not asserted: y (on the worlds of seed 3 the simulated drive moves sideways at 4 Hz,
// 16–35 mm about the moving mean against the real 2.6 mm: the drive, not the ground truth's error),
// the jitter about the 9-row moving mean (on the tiny preset's 40 m blocks the turns dominate yaw)
// and the drift per km (a bounded error over 0.2–1.8 km routes: 1/length), docs/RESULTS.md §5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "steadymap/converters/radar_odometry.h"
#include "steadymap/inspectors/realism_gt.h"
#include "steadymap/simulator/nav.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/rng.h"
#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/traversal.h"
#include "test_util.h"

namespace steadymap::sim {
namespace {

GroundTruthRealism real_full_traversal() {
  const std::string csv = test::shared_data("oxford_radar_robotcar_2019-01-10-11-46-21_gt/gt/radar_odometry.csv").string();
  return ground_truth_realism(read_radar_odometry_csv(csv), Trajectory());
}

/// The rows' error against the truth: per component, robust σ of its second difference / √6 over
/// rows of at least 0.5 m.
Eigen::Vector3d error_jitter(const std::vector<RadarOdometryRecord>& rows, const Trajectory& truth) {
  std::vector<Eigen::Vector3d> e;
  std::vector<bool> moving;
  for (const RadarOdometryRecord& r : rows) {
    Eigen::Isometry3d a, b;
    EXPECT_TRUE(truth.at(r.destination_stamp_us, &a) && truth.at(r.source_stamp_us, &b));
    const Pose2 rel = to_pose2(a.inverse() * b);
    e.emplace_back(r.x - rel.x, r.y - rel.y, r.yaw - rel.yaw);
    moving.push_back(r.x >= 0.5);
  }
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> d;
    for (std::size_t i = 1; i + 1 < e.size(); ++i) {
      if (moving[i - 1] && moving[i] && moving[i + 1]) d.push_back(e[i + 1][k] - 2 * e[i][k] + e[i - 1][k]);
    }
    out[k] = robust_sigma(d) / std::sqrt(6.0);
  }
  return out;
}

/// The ground truth of the first traversal of world `seed`, with `nav`, against its truth.
GroundTruthRealism simulated(const std::string& preset, std::uint64_t seed, const NavConfig& nav, Eigen::Vector3d* error_hf) {
  SimulationConfig config = preset_config(preset);
  config.seed = seed;
  config.nav = nav;
  const Town town = build_town(config.town, config.seed);
  const Traversal trav(town, config, traversal_specs(config).front());
  const NavFiles files = make_nav_files(trav, config.nav, stream_seed(config.seed, kNavStream, 0));
  const std::filesystem::path csv = test::scratch_dir("ground_truth_target_" + preset) / "radar_odometry.csv";
  test::write_text(csv, files.radar_odometry_csv);
  const Eigen::Isometry3d T_stereo_radar = T_stereo("radar");
  std::vector<StampedPose> truth;
  for (Timestamp t = trav.spec().start_us - 1000000; t <= trav.spec().start_us + static_cast<Timestamp>((trav.duration() + 1) * 1e6); t += 10000) {
    truth.push_back({t, trav.T_local_stereo_at(t) * T_stereo_radar});
  }
  const std::vector<RadarOdometryRecord> rows = read_radar_odometry_csv(csv.string());
  const Trajectory T_local_radar(truth);
  *error_hf = error_jitter(rows, T_local_radar);
  return ground_truth_realism(rows, T_local_radar);
}

class GroundTruthTarget : public ::testing::TestWithParam<const char*> {};

TEST_P(GroundTruthTarget, JitterLikeTheRealOneAndNoDrift) {
  const GroundTruthRealism real = real_full_traversal();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const NavConfig nav;
    Eigen::Vector3d error_hf;
    const GroundTruthRealism g = simulated(GetParam(), seed, nav, &error_hf);
    const Eigen::Vector3d expected = std::sqrt(10.0 / 3.0) * Eigen::Vector3d(nav.gt_jitter_x, nav.gt_jitter_y, nav.gt_jitter_yaw);
    char line[512], model[160];
    std::snprintf(line, sizeof line, "%s seed %llu: %.3f km, drift %.3f m (%.2f m/km; real closure %.3f m/km), aligned rmse %.3f m, jitter %.1f mm %.1f mm "
                "%.2f mrad (real %.1f %.1f %.2f), hf %.1f mm %.1f mm %.2f mrad (real %.1f %.1f %.2f)",
                GetParam(), static_cast<unsigned long long>(seed), g.length_m / 1000, g.drift_m, g.drift_per_km, real.closure_per_km,
                g.aligned_rmse_m, g.jitter.x() * 1e3, g.jitter.y() * 1e3, g.jitter.z() * 1e3, real.jitter.x() * 1e3,
                real.jitter.y() * 1e3, real.jitter.z() * 1e3, g.jitter_hf.x() * 1e3, g.jitter_hf.y() * 1e3, g.jitter_hf.z() * 1e3,
                real.jitter_hf.x() * 1e3, real.jitter_hf.y() * 1e3, real.jitter_hf.z() * 1e3);
    std::snprintf(model, sizeof model, "  error hf %.1f mm %.1f mm %.2f mrad (model %.1f %.1f %.2f)", error_hf.x() * 1e3, error_hf.y() * 1e3, error_hf.z() * 1e3,
                expected.x() * 1e3, expected.y() * 1e3, expected.z() * 1e3);
    SCOPED_TRACE(std::string(line) + model);  // the measurements, shown when an assertion fails
    ASSERT_TRUE(g.has_truth);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(error_hf[k] / expected[k], 1.0, 0.3) << "component " << k;
    for (int k : {0, 2}) {
      EXPECT_GE(g.jitter_hf[k] / real.jitter_hf[k], 0.5) << "component " << k;
      EXPECT_LE(g.jitter_hf[k] / real.jitter_hf[k], 1.5) << "component " << k;
    }
    EXPECT_LT(g.aligned_rmse_m, std::sqrt(2.0) * nav.gt_slow_xy);
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, GroundTruthTarget, ::testing::Values("tiny", "demo", "paper"));

}  // namespace
}  // namespace steadymap::sim
