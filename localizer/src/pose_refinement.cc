#include "pose_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "score_math.h"

namespace steadymap::internal {
namespace {

constexpr std::size_t kBlock = 128;  ///< Points per partial sum (fixed: the reduction order).

/// Σ over a block of w·JᵀM⁻¹J (upper triangle 00 01 02 11 12 22) and w·JᵀM⁻¹Δ.
struct PartialSums {
  double H[6] = {0, 0, 0, 0, 0, 0};
  double g[3] = {0, 0, 0};
  std::size_t pairs = 0;
};

/// The pairs of points [begin, end): each point with the map cell that holds it at `pose`, or
/// with the best (lowest l) of that cell's face neighbours when it has none: a point near a cell
/// border still finds its surface, and far pairs drop out by max_mahalanobis.
void add_pairs(const Pose2& pose, const std::vector<Eigen::Vector3d>& points, std::size_t begin, std::size_t end,
               const NdtMapView& map, double d2, double max_l, PartialSums* out) {
  static const int kOffsets[7][3] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const double voxel = map.voxel_size(), inv_voxel = 1.0 / voxel;
  constexpr double kLimit = detail::kPackLimit - 2;  // keys of the cell and its neighbours stay packable
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3d& a = points[i];
    const double rx = c * a.x() - s * a.y(), ry = s * a.x() + c * a.y();  // R(ψ)·a
    const Eigen::Vector3d q(rx + pose.x, ry + pose.y, a.z());
    const double tx = q.x() * inv_voxel, ty = q.y() * inv_voxel, tz = q.z() * inv_voxel;
    if (!(std::abs(tx) < kLimit && std::abs(ty) < kLimit && std::abs(tz) < kLimit)) continue;
    const CellKey base{detail::fast_floor(tx), detail::fast_floor(ty), detail::fast_floor(tz)};
    double best_l = std::numeric_limits<double>::infinity(), best_inv[6] = {0, 0, 0, 0, 0, 0};
    Eigen::Vector3d best_delta = Eigen::Vector3d::Zero();
    for (int j = 0; j < 7; ++j) {
      const CellKey k{base.x + kOffsets[j][0], base.y + kOffsets[j][1], base.z + kOffsets[j][2]};
      const MapGaussian* g = map.table(false).find(detail::pack(k));
      if (!g) continue;
      double inv[6];
      if (!(inverse_sym(g->cov.data(), inv) > 0.0)) continue;
      const Eigen::Vector3d d = cell_center(k, voxel) + Eigen::Vector3d(g->mean[0], g->mean[1], g->mean[2]) - q;
      const double l = quadratic(inv, d.x(), d.y(), d.z());
      if (l < best_l) {
        best_l = l;
        best_delta = d;
        std::copy(inv, inv + 6, best_inv);
      }
      if (j == 0) break;  // the containing cell is occupied: its own surface
    }
    if (!(best_l < max_l)) continue;
    const double w = exp_non_positive(-0.5 * d2 * best_l);
    const double* A = best_inv;  // M⁻¹, upper triangle 00 01 02 11 12 22
    const Eigen::Vector3d& d = best_delta;
    const double v0 = A[0] * d.x() + A[1] * d.y() + A[2] * d.z(), v1 = A[1] * d.x() + A[3] * d.y() + A[4] * d.z();
    // J = [e_x, e_y, (−ry, rx, 0)]: JᵀM⁻¹J and JᵀM⁻¹Δ in closed form.
    out->H[0] += w * A[0];
    out->H[1] += w * A[1];
    out->H[2] += w * (-ry * A[0] + rx * A[1]);
    out->H[3] += w * A[3];
    out->H[4] += w * (-ry * A[1] + rx * A[3]);
    out->H[5] += w * (ry * ry * A[0] - 2.0 * rx * ry * A[1] + rx * rx * A[3]);
    out->g[0] += w * v0;
    out->g[1] += w * v1;
    out->g[2] += w * (-ry * v0 + rx * v1);
    ++out->pairs;
  }
}

}  // namespace

std::vector<Eigen::Vector3d> prepare_points(const std::vector<Eigen::Vector3d>& points_vehicle,
                                            const SharedAttitude& attitude, std::size_t max_points) {
  const Eigen::Matrix3d R = attitude.rotation();
  const std::size_t n = points_vehicle.size();
  const std::size_t keep = (max_points == 0 || n <= max_points) ? n : max_points;
  std::vector<Eigen::Vector3d> out;
  out.reserve(keep);
  for (std::size_t i = 0; i < keep; ++i) out.push_back(R * points_vehicle[i * n / keep] + Eigen::Vector3d(0, 0, attitude.z));
  return out;
}

RefinedPose refine_pose(const Pose2& start, const Eigen::Matrix3d& prior_covariance, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<PreparedScanCell>& scored_scan, const NdtMapView& map,
                        const MeasurementConfig& measurement, const RefinementConfig& config,
                        const MeasurementModel& score_model, WorkerPool* pool, std::size_t parallel_from) {
  RefinedPose out;
  out.pose = start;
  if (points.empty()) {
    out.why = "no scan points";
    return out;
  }
  // The prior: the cloud's covariance with the floors added, so that a collapsed cloud does not pin the fit.
  Eigen::Matrix3d P = prior_covariance;
  P(0, 0) += config.prior_min_std_xy * config.prior_min_std_xy;
  P(1, 1) += config.prior_min_std_xy * config.prior_min_std_xy;
  P(2, 2) += config.prior_min_std_yaw * config.prior_min_std_yaw;
  const Eigen::LDLT<Eigen::Matrix3d> prior(P);
  if (prior.info() != Eigen::Success) {
    out.why = "singular prior";
    return out;
  }
  const Eigen::Matrix3d P_inv = prior.solve(Eigen::Matrix3d::Identity());
  const std::size_t blocks = (points.size() + kBlock - 1) / kBlock;
  std::vector<PartialSums> partial(blocks);
  Pose2 pose = start;
  while (out.iterations < config.max_iterations) {
    std::fill(partial.begin(), partial.end(), PartialSums{});
    const auto add_blocks = [&](std::size_t b0, std::size_t b1) {
      for (std::size_t b = b0; b < b1; ++b) {
        add_pairs(pose, points, b * kBlock, std::min(points.size(), (b + 1) * kBlock), map, measurement.d2,
                  config.max_mahalanobis, &partial[b]);
      }
    };
    // A few hundred points: waking the pool's threads costs more than it saves.
    if (points.size() >= parallel_from) pool->run(blocks, add_blocks);
    else add_blocks(0, blocks);
    Eigen::Matrix3d H = P_inv;
    Eigen::Vector3d g = P_inv * Eigen::Vector3d(start.x - pose.x, start.y - pose.y, wrap_angle(start.yaw - pose.yaw));
    out.pairs = 0;
    for (const PartialSums& p : partial) {  // fixed order
      H(0, 0) += p.H[0], H(0, 1) += p.H[1], H(0, 2) += p.H[2], H(1, 1) += p.H[3], H(1, 2) += p.H[4], H(2, 2) += p.H[5];
      g += Eigen::Vector3d(p.g[0], p.g[1], p.g[2]);
      out.pairs += p.pairs;
    }
    H(1, 0) = H(0, 1), H(2, 0) = H(0, 2), H(2, 1) = H(1, 2);
    ++out.iterations;
    const Eigen::LDLT<Eigen::Matrix3d> solver(H);
    if (out.pairs == 0 || solver.info() != Eigen::Success) break;
    const Eigen::Vector3d step = solver.solve(g);
    if (!step.allFinite()) break;
    pose.x += step.x();
    pose.y += step.y();
    pose.yaw = wrap_angle(pose.yaw + step.z());
    if (std::hypot(step.x(), step.y()) < config.min_step_xy && std::abs(step.z()) < config.min_step_yaw) break;
  }
  if (out.pairs == 0) {
    out.pose = start;
    out.why = "no scan point pairs with the map";
    return out;
  }
  const double shift = std::hypot(pose.x - start.x, pose.y - start.y);
  const double yaw_shift = std::abs(wrap_angle(pose.yaw - start.yaw));
  if (!(shift <= config.max_correction_xy && yaw_shift <= config.max_correction_yaw)) {
    out.why = "correction beyond the limits";
    return out;
  }
  // Not worse than the start in the filter's own score (its scan cells, containing map cells).
  const double before = score_model.score(start.x, start.y, start.yaw, scored_scan).log_weight_increment;
  const double after = score_model.score(pose.x, pose.y, pose.yaw, scored_scan).log_weight_increment;
  if (!(after >= before)) {
    out.why = "lower score than the mean";
    return out;
  }
  out.pose = pose;
  out.accepted = true;
  return out;
}

}  // namespace steadymap::internal
