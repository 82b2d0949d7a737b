#include "steadymap/converters/gt_alignment.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

/// r = R(yaw)·p_G + (x, y) − p_world, parameters {x, y, yaw}.
struct Se2Residual {
  Eigen::Vector2d p_G, p_world;
  template <typename T>
  bool operator()(const T* const T_world_G, T* r) const {
    const T c = ceres::cos(T_world_G[2]), s = ceres::sin(T_world_G[2]);
    r[0] = c * p_G.x() - s * p_G.y() + T_world_G[0] - p_world.x();
    r[1] = s * p_G.x() + c * p_G.y() + T_world_G[1] - p_world.y();
    return true;
  }
};

ceres::LossFunction* make_loss(const AlignmentOptions& o) {
  switch (o.loss) {
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(o.loss_scale_m);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(o.loss_scale_m);
    case RobustLoss::kNone:
      break;
  }
  return nullptr;
}

void require_pairs(const std::vector<AlignmentPair>& pairs) {
  if (pairs.size() < 2) {
    throw InputError("ground-truth alignment: expected at least 2 matched (ground truth, odometry) stamps, found " +
                     std::to_string(pairs.size()) + " (do the time spans overlap?)");
  }
}

/// Ceres also reports why it stopped through glog, on stderr (before InitGoogleLogging glog writes
/// every message there). The Summary carries the same reasons into AlignmentResult::message, so
/// glog keeps only its fatal messages; set once, never restored (no thread races on the flag).
void silence_ceres_log() {
  static const bool silenced = [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    return true;
  }();
  (void)silenced;
}

Eigen::Vector2d apply(const Pose2& T, const Eigen::Vector2d& p) {
  const double c = std::cos(T.yaw), s = std::sin(T.yaw);
  return {c * p.x() - s * p.y() + T.x, s * p.x() + c * p.y() + T.y};
}

}  // namespace

std::string AlignmentOptions::validate() const {
  if (!(loss_scale_m > 0)) return "loss_scale_m must be > 0, found " + std::to_string(loss_scale_m);
  if (max_gap_us <= 0) return "max_gap_us must be > 0, found " + std::to_string(max_gap_us);
  if (max_iterations < 1) return "max_iterations must be ≥ 1, found " + std::to_string(max_iterations);
  if (from_us != 0 && to_us != 0 && to_us < from_us) return "to_us must be ≥ from_us";
  return "";
}

Eigen::Isometry3d AlignmentResult::T_world_G_3d() const {
  Eigen::Isometry3d T = to_isometry(T_world_G);
  T.translation().z() = z_world_m;
  return T;
}

double alignment_rmse(const std::vector<AlignmentPair>& pairs, const Pose2& T_world_G) {
  if (pairs.empty()) return 0;
  double sum = 0;
  for (const AlignmentPair& p : pairs) sum += (apply(T_world_G, p.p_G) - p.p_world).squaredNorm();
  return std::sqrt(sum / static_cast<double>(pairs.size()));
}

Pose2 fit_se2_closed_form(const std::vector<AlignmentPair>& pairs) {
  require_pairs(pairs);
  Eigen::Vector2d mean_G = Eigen::Vector2d::Zero(), mean_w = Eigen::Vector2d::Zero();
  for (const AlignmentPair& p : pairs) {
    mean_G += p.p_G;
    mean_w += p.p_world;
  }
  mean_G /= static_cast<double>(pairs.size());
  mean_w /= static_cast<double>(pairs.size());
  double sin_sum = 0, cos_sum = 0;  // Σ a×b and Σ a·b of the centred points
  for (const AlignmentPair& p : pairs) {
    const Eigen::Vector2d a = p.p_G - mean_G, b = p.p_world - mean_w;
    sin_sum += a.x() * b.y() - a.y() * b.x();
    cos_sum += a.dot(b);
  }
  Pose2 T{0, 0, std::atan2(sin_sum, cos_sum)};
  const Eigen::Vector2d t = mean_w - apply(T, mean_G);
  return Pose2{t.x(), t.y(), T.yaw};
}

AlignmentResult fit_se2_ceres(const std::vector<AlignmentPair>& pairs, const AlignmentOptions& options) {
  if (const std::string bad = options.validate(); !bad.empty()) throw InputError("alignment options: " + bad);
  require_pairs(pairs);
  double x[3] = {0, 0, 0};
  ceres::Problem problem;
  for (const AlignmentPair& p : pairs) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Se2Residual, 2, 3>(new Se2Residual{p.p_G, p.p_world}),
                             make_loss(options), x);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-12;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  silence_ceres_log();
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  AlignmentResult r;
  r.T_world_G = Pose2{x[0], x[1], wrap_angle(x[2])};
  r.num_pairs = pairs.size();
  r.initial_rmse_m = alignment_rmse(pairs, Pose2{});
  r.rmse_m = alignment_rmse(pairs, r.T_world_G);
  r.converged = summary.termination_type == ceres::CONVERGENCE && std::isfinite(r.rmse_m);
  r.iterations = static_cast<int>(summary.iterations.size());
  r.message = summary.BriefReport();
  if (options.fit_height) {
    for (const AlignmentPair& p : pairs) r.z_world_m += p.z_world / static_cast<double>(pairs.size());
  }
  return r;
}

std::vector<AlignmentPair> match_pairs(const Trajectory& T_G_radar, const std::vector<StampedPosition>& odometry_world,
                                       const AlignmentOptions& options) {
  std::vector<AlignmentPair> pairs;
  const auto by_stamp = [](const StampedPosition& p, Timestamp t) { return p.stamp_us < t; };
  for (const StampedPose& g : T_G_radar.poses()) {
    const Timestamp t = g.stamp_us;
    if ((options.from_us != 0 && t < options.from_us) || (options.to_us != 0 && t > options.to_us)) continue;
    auto it = std::lower_bound(odometry_world.begin(), odometry_world.end(), t, by_stamp);
    if (it == odometry_world.end()) continue;
    Eigen::Vector3d p = it->p;
    if (it->stamp_us != t) {
      if (it == odometry_world.begin()) continue;
      const StampedPosition& a = *(it - 1);
      if (it->stamp_us - a.stamp_us > options.max_gap_us) continue;
      const double f = static_cast<double>(t - a.stamp_us) / static_cast<double>(it->stamp_us - a.stamp_us);
      p = (1.0 - f) * a.p + f * it->p;
    }
    pairs.push_back({t, g.T_world_body.translation().head<2>(), p.head<2>(), p.z()});
  }
  return pairs;
}

Trajectory aligned_radar_trajectory(const Trajectory& T_G_radar, const AlignmentResult& alignment) {
  const Eigen::Isometry3d T_world_G = alignment.T_world_G_3d();
  std::vector<StampedPose> poses;
  poses.reserve(T_G_radar.size());
  for (const StampedPose& p : T_G_radar.poses()) poses.push_back({p.stamp_us, T_world_G * p.T_world_body});
  return Trajectory(std::move(poses), "aligned ground truth");
}

Trajectory velodyne_trajectory(const Trajectory& T_world_radar, const Eigen::Isometry3d& T_radar_velo,
                               const std::vector<Timestamp>& stamps, std::size_t* outside) {
  const SensorTrajectory velodyne(T_world_radar, T_radar_velo);
  const auto span = [&] {
    return "[" + (T_world_radar.empty() ? std::string("empty")
                                        : std::to_string(T_world_radar.first_stamp()) + ", " + std::to_string(T_world_radar.last_stamp())) +
           "]";
  };
  std::vector<StampedPose> poses;
  poses.reserve(stamps.size());
  for (Timestamp t : stamps) {
    if (!velodyne.covers(t)) {
      if (!outside) throw InputError("ground truth: scan stamp " + std::to_string(t) + " lies outside the ground truth's span " + span());
      ++*outside;
      continue;
    }
    poses.push_back({t, velodyne.T_world_sensor(t)});
  }
  if (poses.empty() && !stamps.empty()) {
    throw InputError("ground truth: none of the " + std::to_string(stamps.size()) + " scan stamps lies within the ground truth's span " + span());
  }
  return Trajectory(std::move(poses), "Velodyne ground truth");
}

double path_length(const Trajectory& trajectory) {
  double length = 0;
  const auto& poses = trajectory.poses();
  for (std::size_t i = 1; i < poses.size(); ++i) {
    length += (poses[i].T_world_body.translation() - poses[i - 1].T_world_body.translation()).norm();
  }
  return length;
}

}  // namespace steadymap
