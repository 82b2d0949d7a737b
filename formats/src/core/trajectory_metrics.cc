#include "steadymap/formats/core/trajectory_metrics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

double rmse(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

// First index from which every error within `window` seconds stays under the threshold and the
// trajectory does not leave it afterwards for `window` seconds or longer. A run that drifts away
// for good after a good start (the mean of a uniform start cloud sits on the known initial pose:
// near the truth for the first seconds) has not converged; one that returns has, from its return.
std::size_t convergence_index(const std::vector<double>& errors, const std::vector<Timestamp>& stamps,
                              const EvaluationConfig& config, bool* converged) {
  const auto window_us = static_cast<Timestamp>(config.convergence_window * 1e6);
  std::size_t inside_from = 0, outside_from = 0, start = 0;
  bool inside = false, outside = false, found = false;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (errors[i] < config.convergence_threshold) {
      outside = false;
      if (!inside) inside_from = i, inside = true;
      if (!found && stamps[i] - stamps[inside_from] >= window_us) start = inside_from, found = true;
    } else {
      inside = false;
      if (!outside) outside_from = i, outside = true;
      if (found && stamps[i] - stamps[outside_from] >= window_us) found = false;  // left it for good
    }
  }
  if (found) {
    *converged = true;
    return start;
  }
  *converged = false;
  return errors.size();
}

}  // namespace

EvaluationResult evaluate_trajectory(const Trajectory& estimate, const Trajectory& reference, const EvaluationConfig& config) {
  EvaluationResult r;
  r.estimates = estimate.size();
  std::vector<Eigen::Isometry3d> est, ref;
  std::vector<Timestamp> stamps;
  for (const StampedPose& p : estimate.poses()) {
    Eigen::Isometry3d T_ref;
    if (!reference.at(p.stamp_us, &T_ref)) continue;
    est.push_back(p.T_world_body);
    ref.push_back(T_ref);
    stamps.push_back(p.stamp_us);
  }
  r.associated = est.size();
  if (r.associated == 0) {
    throw InputError("evaluate: no estimate time stamp lies within the reference trajectory's time span");
  }
  for (std::size_t i = 0; i < est.size(); ++i) r.errors.push_back((est[i].translation() - ref[i].translation()).norm());
  double sum = 0;
  for (double e : r.errors) sum += e, r.ate_max = std::max(r.ate_max, e);
  r.ate_mean = sum / static_cast<double>(r.errors.size());
  r.ate_rmse = rmse(r.errors);
  std::vector<double> xy;
  for (std::size_t i = 0; i < est.size(); ++i) xy.push_back((est[i].translation() - ref[i].translation()).head<2>().norm());
  r.ate_xy_rmse = rmse(xy);

  std::vector<double> rpe, rpe_yaw;
  for (std::size_t i = 0; i + 1 < est.size(); ++i) {
    // E_i = (Q_i⁻¹ Q_{i+1})⁻¹ (P_i⁻¹ P_{i+1}), Q the reference, P the estimate.
    const Eigen::Isometry3d E = (ref[i].inverse() * ref[i + 1]).inverse() * (est[i].inverse() * est[i + 1]);
    rpe.push_back(E.translation().norm());
    rpe_yaw.push_back(Eigen::AngleAxisd(E.linear()).angle());
  }
  r.rpe_rmse = rmse(rpe);
  r.rpe_yaw_rmse = rmse(rpe_yaw);

  const std::size_t c = convergence_index(r.errors, stamps, config, &r.converged);
  if (r.converged) {
    r.convergence_time = static_cast<double>(stamps[c] - stamps[0]) * 1e-6;
    r.ate_rmse_converged = rmse(std::vector<double>(r.errors.begin() + static_cast<std::ptrdiff_t>(c), r.errors.end()));
    r.ate_xy_rmse_converged = rmse(std::vector<double>(xy.begin() + static_cast<std::ptrdiff_t>(c), xy.end()));
  }
  return r;
}

}  // namespace steadymap
