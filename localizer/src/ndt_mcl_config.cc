#include "steadymap/localizer/ndt_mcl_config.h"

#include <cmath>
#include <sstream>

#include "steadymap/localizer/localization_result.h"

namespace steadymap {
namespace {

/// Collects the first violated constraint as "<field>: expected <what>, found <value>".
class Checker {
 public:
  void require(bool ok, const char* field, const char* expected, double found) {
    if (ok || !error_.empty()) return;
    std::ostringstream s;
    s << field << ": expected " << expected << ", found " << found;
    error_ = s.str();
  }
  /// Empty when every constraint held.
  const std::string& error() const { return error_; }

 private:
  std::string error_;
};

bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }
bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

void check_axis(Checker* c, const MotionAxisNoise& a, const char* trans, const char* yaw, const char* offset) {
  c->require(finite_non_negative(a.trans_coeff), trans, "a finite value >= 0", a.trans_coeff);
  c->require(finite_non_negative(a.yaw_coeff), yaw, "a finite value >= 0", a.yaw_coeff);
  c->require(finite_non_negative(a.offset), offset, "a finite value >= 0", a.offset);
}

}  // namespace

std::string NdtMclConfig::validate() const {
  Checker c;
  c.require(num_particles >= 1, "num_particles", ">= 1", static_cast<double>(num_particles));
  // Stated limit, checked before the particle arrays are allocated (no bad_alloc reaches the user).
  c.require(num_particles <= 1000000, "num_particles", "<= 1000000", static_cast<double>(num_particles));
  c.require(search_particles <= 1000000, "search_particles", "<= 1000000", static_cast<double>(search_particles));
  c.require(num_threads >= 1 && num_threads <= 256, "num_threads", "1..256", static_cast<double>(num_threads));
  check_axis(&c, motion.x, "motion.x.trans_coeff", "motion.x.yaw_coeff", "motion.x.offset");
  check_axis(&c, motion.y, "motion.y.trans_coeff", "motion.y.yaw_coeff", "motion.y.offset");
  check_axis(&c, motion.yaw, "motion.yaw.trans_coeff", "motion.yaw.yaw_coeff", "motion.yaw.offset");
  c.require(finite_positive(motion.gap_translation), "motion.gap_translation", "> 0 [m]", motion.gap_translation);
  const MeasurementConfig& m = measurement;
  c.require(finite_positive(m.d2), "measurement.d2", "> 0", m.d2);
  c.require(finite_non_negative(m.d3), "measurement.d3", ">= 0", m.d3);
  c.require(finite_positive(m.d4), "measurement.d4", "> 0", m.d4);
  c.require(finite_positive(m.loglik_scale), "measurement.loglik_scale", "> 0", m.loglik_scale);
  c.require(finite_positive(m.loglik_max_mahalanobis), "measurement.loglik_max_mahalanobis", "> 0", m.loglik_max_mahalanobis);
  c.require(finite_positive(m.inlier_mahalanobis), "measurement.inlier_mahalanobis", "> 0", m.inlier_mahalanobis);
  c.require(finite_non_negative(m.shared_rotation_max_yaw_std), "measurement.shared_rotation_max_yaw_std", ">= 0 [rad]",
            m.shared_rotation_max_yaw_std);
  c.require(std::isfinite(m.coarse_min_position_std) && m.coarse_min_position_std >= status.converged_position_std,
            "measurement.coarse_min_position_std", ">= status.converged_position_std [m]", m.coarse_min_position_std);
  c.require(m.scan_min_points >= 3, "measurement.scan_min_points", ">= 3", m.scan_min_points);
  c.require(m.scan_min_eigen_ratio > 0.0 && m.scan_min_eigen_ratio <= 1.0, "measurement.scan_min_eigen_ratio", "in (0, 1]",
            m.scan_min_eigen_ratio);
  c.require(resampling.ess_fraction >= 0.0 && resampling.ess_fraction <= 1.0, "resampling.ess_fraction", "in [0, 1]",
            resampling.ess_fraction);
  const RougheningConfig& r = roughening;
  c.require(finite_non_negative(r.xy_fraction), "roughening.xy_fraction", ">= 0", r.xy_fraction);
  c.require(finite_non_negative(r.xy_min), "roughening.xy_min", ">= 0 [m]", r.xy_min);
  c.require(std::isfinite(r.xy_max) && r.xy_max >= r.xy_min, "roughening.xy_max", ">= roughening.xy_min [m]", r.xy_max);
  c.require(finite_non_negative(r.yaw_fraction), "roughening.yaw_fraction", ">= 0", r.yaw_fraction);
  c.require(finite_non_negative(r.yaw_min), "roughening.yaw_min", ">= 0 [rad]", r.yaw_min);
  c.require(std::isfinite(r.yaw_max) && r.yaw_max >= r.yaw_min, "roughening.yaw_max", ">= roughening.yaw_min [rad]", r.yaw_max);
  c.require(map.coarse_factor >= 1 && map.coarse_factor <= 16, "map.coarse_factor", "1..16", map.coarse_factor);
  const StatusConfig& s = status;
  c.require(finite_positive(s.converged_position_std), "status.converged_position_std", "> 0 [m]", s.converged_position_std);
  c.require(finite_positive(s.converged_yaw_std), "status.converged_yaw_std", "> 0 [rad]", s.converged_yaw_std);
  c.require(s.min_match_fraction >= 0.0 && s.min_match_fraction <= 1.0, "status.min_match_fraction", "in [0, 1]",
            s.min_match_fraction);
  c.require(s.accept_match_fraction >= s.min_match_fraction && s.accept_match_fraction <= 1.0,
            "status.accept_match_fraction", "in [status.min_match_fraction, 1]", s.accept_match_fraction);
  c.require(s.relative_match_fraction >= 0.0 && s.relative_match_fraction <= 1.0, "status.relative_match_fraction",
            "in [0, 1]", s.relative_match_fraction);
  c.require(s.match_level_updates >= 1, "status.match_level_updates", ">= 1", static_cast<double>(s.match_level_updates));
  c.require(s.lost_after_bad_updates >= 1, "status.lost_after_bad_updates", ">= 1", static_cast<double>(s.lost_after_bad_updates));
  c.require(s.recovered_after_good_updates >= 1, "status.recovered_after_good_updates", ">= 1",
            static_cast<double>(s.recovered_after_good_updates));
  c.require(s.max_initialising_updates >= 1, "status.max_initialising_updates", ">= 1",
            static_cast<double>(s.max_initialising_updates));
  c.require(s.recovery_fraction >= 0.0 && s.recovery_fraction <= 1.0, "status.recovery_fraction", "in [0, 1]", s.recovery_fraction);
  c.require(s.recovery_interval >= 1, "status.recovery_interval", ">= 1", static_cast<double>(s.recovery_interval));
  c.require(finite_positive(s.recovery_radius_initial), "status.recovery_radius_initial", "> 0 [m]", s.recovery_radius_initial);
  c.require(std::isfinite(s.recovery_radius_growth) && s.recovery_radius_growth >= 1.0, "status.recovery_radius_growth", ">= 1",
            s.recovery_radius_growth);
  c.require(finite_positive(s.recovery_yaw_initial), "status.recovery_yaw_initial", "> 0 [rad]", s.recovery_yaw_initial);
  c.require(std::isfinite(s.recovery_radius_max) && s.recovery_radius_max >= s.recovery_radius_initial,
            "status.recovery_radius_max", ">= status.recovery_radius_initial [m]", s.recovery_radius_max);
  const RefinementConfig& f = refinement;
  c.require(f.max_iterations >= 1 && f.max_iterations <= 100, "refinement.max_iterations", "1..100",
            static_cast<double>(f.max_iterations));
  c.require(finite_non_negative(f.min_step_xy), "refinement.min_step_xy", ">= 0 [m]", f.min_step_xy);
  c.require(finite_non_negative(f.min_step_yaw), "refinement.min_step_yaw", ">= 0 [rad]", f.min_step_yaw);
  c.require(finite_non_negative(f.max_correction_xy), "refinement.max_correction_xy", ">= 0 [m]", f.max_correction_xy);
  c.require(finite_non_negative(f.max_correction_yaw), "refinement.max_correction_yaw", ">= 0 [rad]", f.max_correction_yaw);
  c.require(finite_positive(f.prior_std_z), "refinement.prior_std_z", "> 0 [m]", f.prior_std_z);
  c.require(finite_non_negative(f.max_correction_z), "refinement.max_correction_z", ">= 0 [m]", f.max_correction_z);
  c.require(finite_positive(f.ground_search_z) && f.ground_search_z <= 10.0, "refinement.ground_search_z", "in (0, 10] [m]",
            f.ground_search_z);
  c.require(finite_positive(f.prior_min_std_xy), "refinement.prior_min_std_xy", "> 0 [m]", f.prior_min_std_xy);
  c.require(finite_positive(f.prior_min_std_yaw), "refinement.prior_min_std_yaw", "> 0 [rad]", f.prior_min_std_yaw);
  c.require(finite_positive(f.max_mahalanobis), "refinement.max_mahalanobis", "> 0", f.max_mahalanobis);
  c.require(f.scan_merge_factor >= 1 && f.scan_merge_factor <= 16, "refinement.scan_merge_factor", "1..16",
            f.scan_merge_factor);
  c.require(f.scan_min_points >= 1, "refinement.scan_min_points", ">= 1", static_cast<double>(f.scan_min_points));
  c.require(finite_non_negative(map.load_radius), "map.load_radius", ">= 0 [m]", map.load_radius);
  c.require(map.max_cached_submaps >= 1, "map.max_cached_submaps", ">= 1", static_cast<double>(map.max_cached_submaps));
  return c.error();
}

std::vector<AdditionSwitch> steadymap_additions(const NdtMclConfig& c) {
  const RefinementConfig& f = c.refinement;
  const MeasurementConfig& m = c.measurement;
  return {
      {"refinement", "refinement.enabled: false", f.enabled},
      {"cloud shift", "refinement.shift_particles: false", f.shift_particles},
      {"z fit", "refinement.max_correction_z: 0", f.max_correction_z > 0.0},
      {"ground following", "refinement.ground_height_while_lost: false", f.ground_height_while_lost},
      {"search particles", "search_particles: 0 (<= num_particles)", c.search_particles > c.num_particles},
      {"coarse level", "measurement.coarse_until_converged: false", m.coarse_until_converged},
      {"roughening", "roughening.enabled: false", c.roughening.enabled},
      {"search resampling", "resampling.every_update_while_searching: false", c.resampling.every_update_while_searching},
      {"re-seeding", "status.recovery_enabled: false", c.status.recovery_enabled},
      {"scan cell cap", "measurement.max_scan_cells: 0", m.max_scan_cells > 0},
      {"shared rotation", "measurement.shared_rotation_max_yaw_std: 0", m.shared_rotation_max_yaw_std > 0.0},
  };
}

const char* to_string(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kUninitialized: return "uninitialized";
    case LocalizationStatus::kInitializing: return "initializing";
    case LocalizationStatus::kTracking: return "tracking";
    case LocalizationStatus::kLost: return "lost";
  }
  return "unknown";
}

}  // namespace steadymap
