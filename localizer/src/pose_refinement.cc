#include "pose_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "score_math.h"

namespace steadymap::internal {
namespace {

constexpr std::size_t kBlock = 128;  ///< Points per partial sum (fixed: the reduction order).
constexpr double kFlatRatio = 0.1;   ///< A map cell is flat when σ_z² < this · min(σ_x², σ_y²).

/// Σ over a block of w·JᵀM⁻¹J and w·JᵀM⁻¹Δ for the parameters (x, y, ψ, z).
struct PartialSums {
  Eigen::Matrix4d H = Eigen::Matrix4d::Zero();
  Eigen::Vector4d g = Eigen::Vector4d::Zero();
  std::size_t pairs = 0;
};

bool is_flat(const MapGaussian& g) { return g.cov[5] < kFlatRatio * std::min(g.cov[0], g.cov[3]); }

/// The pairs of points [begin, end): each point with the map cell that holds it at `pose`, or
/// with the best (lowest l) of that cell's face neighbours when it has none: a point near a cell
/// border still finds its surface, and far pairs drop out by max_mahalanobis.
void add_pairs(const Pose2& pose, double dz, const std::vector<Eigen::Vector3d>& points, std::size_t begin, std::size_t end,
               const NdtMapView& map, double d2, double max_l, PartialSums* out) {
  static const int kOffsets[7][3] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const double voxel = map.voxel_size(), inv_voxel = 1.0 / voxel;
  constexpr double kLimit = kPackLimit - 2;  // keys of the cell and its neighbours stay packable
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3d& a = points[i];
    const double rx = c * a.x() - s * a.y(), ry = s * a.x() + c * a.y();  // R(ψ)·a
    const Eigen::Vector3d q(rx + pose.x, ry + pose.y, a.z() + dz);
    const double tx = q.x() * inv_voxel, ty = q.y() * inv_voxel, tz = q.z() * inv_voxel;
    if (!(std::abs(tx) < kLimit && std::abs(ty) < kLimit && std::abs(tz) < kLimit)) continue;
    const CellKey base{fast_floor(tx), fast_floor(ty), fast_floor(tz)};
    double best_l = std::numeric_limits<double>::infinity(), best_inv[6] = {0, 0, 0, 0, 0, 0};
    bool best_flat = false;
    Eigen::Vector3d best_delta = Eigen::Vector3d::Zero();
    for (int j = 0; j < 7; ++j) {
      const CellKey k{base.x + kOffsets[j][0], base.y + kOffsets[j][1], base.z + kOffsets[j][2]};
      const MapGaussian* g = map.table(false).find(pack_key(k));
      if (!g) continue;
      double inv[6];
      if (!(inverse_sym(g->cov.data(), inv) > 0.0)) continue;
      const Eigen::Vector3d d = cell_center(k, voxel) + Eigen::Vector3d(g->mean[0], g->mean[1], g->mean[2]) - q;
      const double l = quadratic(inv, d.x(), d.y(), d.z());
      if (l < best_l) {
        best_l = l;
        best_delta = d;
        std::copy(inv, inv + 6, best_inv);
        // Only a flat cell (the ground, a roof) tells the height: a wall cell's z spread is cut
        // by the cell's own 0.6 m extent, which would pull z to the cell centres.
        best_flat = is_flat(*g);
      }
      if (j == 0) break;  // the containing cell is occupied: its own surface
    }
    if (!(best_l < max_l)) continue;
    const double w = exp_non_positive(-0.5 * d2 * best_l);
    const double* A = best_inv;  // M⁻¹, upper triangle 00 01 02 11 12 22
    const Eigen::Vector3d& d = best_delta;
    const double f = best_flat ? w : 0.0;  // the z column of J is e_z for flat cells, else 0
    const double v0 = A[0] * d.x() + A[1] * d.y() + A[2] * d.z(), v1 = A[1] * d.x() + A[3] * d.y() + A[4] * d.z(),
                 v2 = A[2] * d.x() + A[4] * d.y() + A[5] * d.z();
    // J = [e_x, e_y, (−ry, rx, 0), e_z]: JᵀM⁻¹J and JᵀM⁻¹Δ in closed form, parameters (x, y, ψ, z).
    Eigen::Matrix4d& H = out->H;
    H(0, 0) += w * A[0];
    H(0, 1) += w * A[1];
    H(0, 2) += w * (-ry * A[0] + rx * A[1]);
    H(0, 3) += f * A[2];
    H(1, 1) += w * A[3];
    H(1, 2) += w * (-ry * A[1] + rx * A[3]);
    H(1, 3) += f * A[4];
    H(2, 2) += w * (ry * ry * A[0] - 2.0 * rx * ry * A[1] + rx * rx * A[3]);
    H(2, 3) += f * (-ry * A[2] + rx * A[4]);
    H(3, 3) += f * A[5];
    out->g[0] += w * v0;
    out->g[1] += w * v1;
    out->g[2] += w * (-ry * v0 + rx * v1);
    out->g[3] += f * v2;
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
  // The prior on (x, y, ψ, z): the cloud's covariance with the floors added, so that a collapsed
  // cloud does not pin the fit, and the odometry's z with prior_std_z.
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P.topLeftCorner<3, 3>() = prior_covariance;
  P(0, 0) += config.prior_min_std_xy * config.prior_min_std_xy;
  P(1, 1) += config.prior_min_std_xy * config.prior_min_std_xy;
  P(2, 2) += config.prior_min_std_yaw * config.prior_min_std_yaw;
  P(3, 3) = config.prior_std_z * config.prior_std_z;
  const Eigen::LDLT<Eigen::Matrix4d> prior(P);
  if (prior.info() != Eigen::Success || !(prior.vectorD().minCoeff() > 0.0)) {
    out.why = "singular prior";
    return out;
  }
  const Eigen::Matrix4d P_inv = prior.solve(Eigen::Matrix4d::Identity());
  const std::size_t blocks = (points.size() + kBlock - 1) / kBlock;
  std::vector<PartialSums> partial(blocks);
  Pose2 pose = start;
  double dz = 0.0;
  while (out.iterations < config.max_iterations) {
    std::fill(partial.begin(), partial.end(), PartialSums{});
    const auto add_blocks = [&](std::size_t b0, std::size_t b1) {
      for (std::size_t b = b0; b < b1; ++b) {
        add_pairs(pose, dz, points, b * kBlock, std::min(points.size(), (b + 1) * kBlock), map, measurement.d2,
                  config.max_mahalanobis, &partial[b]);
      }
    };
    // A few hundred points: waking the pool's threads costs more than it saves.
    if (points.size() >= parallel_from) pool->run(blocks, add_blocks);
    else add_blocks(0, blocks);
    Eigen::Matrix4d H_upper = P_inv;
    Eigen::Vector4d g = P_inv * Eigen::Vector4d(start.x - pose.x, start.y - pose.y, wrap_angle(start.yaw - pose.yaw), -dz);
    out.pairs = 0;
    for (const PartialSums& p : partial) {  // fixed order
      H_upper += p.H;
      g += p.g;
      out.pairs += p.pairs;
    }
    const Eigen::Matrix4d H = H_upper.selfadjointView<Eigen::Upper>();  // the sums fill the upper triangle only
    ++out.iterations;
    const Eigen::LDLT<Eigen::Matrix4d> solver(H);
    if (out.pairs == 0 || solver.info() != Eigen::Success) break;
    const Eigen::Vector4d step = solver.solve(g);
    if (!step.allFinite()) break;
    pose.x += step[0];
    pose.y += step[1];
    pose.yaw = wrap_angle(pose.yaw + step[2]);
    dz += step[3];
    if (std::hypot(step[0], step[1]) < config.min_step_xy && std::abs(step[2]) < config.min_step_yaw &&
        std::abs(step[3]) < config.min_step_xy) {
      break;
    }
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
  // A larger height error (the odometry's z after a long search) is corrected over several updates.
  dz = std::clamp(dz, -config.max_correction_z, config.max_correction_z);
  // Not worse than the start in the filter's own score (its scan cells, containing map cells).
  std::vector<PreparedScanCell> lifted = scored_scan;
  for (PreparedScanCell& c : lifted) c.az += dz;
  const double before = score_model.score(start.x, start.y, start.yaw, scored_scan).log_weight_increment;
  const double after = score_model.score(pose.x, pose.y, pose.yaw, lifted).log_weight_increment;
  if (!(after >= before)) {
    out.why = "lower score than the mean";
    return out;
  }
  out.pose = pose;
  out.dz = dz;
  out.accepted = true;
  return out;
}

double ground_height_offset(const Pose2& pose, const std::vector<PreparedScanCell>& ground_cells, const NdtMapView& map,
                            double search_z, std::size_t min_pairs) {
  const double voxel = map.voxel_size(), inv_voxel = 1.0 / voxel;
  constexpr double kLimit = kPackLimit - 2;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const int reach = static_cast<int>(std::ceil(search_z * inv_voxel));
  std::vector<double> offsets;
  for (const PreparedScanCell& cell : ground_cells) {
    const double qx = c * cell.ax - s * cell.ay + pose.x, qy = s * cell.ax + c * cell.ay + pose.y, qz = cell.az;
    if (!(std::abs(qx * inv_voxel) < kLimit && std::abs(qy * inv_voxel) < kLimit && std::abs(qz * inv_voxel) < kLimit)) continue;
    const CellKey base{fast_floor(qx * inv_voxel), fast_floor(qy * inv_voxel), fast_floor(qz * inv_voxel)};
    double best = std::numeric_limits<double>::infinity();
    for (int dz = -reach; dz <= reach; ++dz) {
      const CellKey k{base.x, base.y, base.z + dz};
      const MapGaussian* g = map.table(false).find(pack_key(k));
      if (!g || !is_flat(*g)) continue;
      const double offset = cell_center(k, voxel).z() + g->mean[2] - qz;
      if (std::abs(offset) <= search_z && std::abs(offset) < std::abs(best)) best = offset;
    }
    if (std::isfinite(best)) offsets.push_back(best);
  }
  if (offsets.size() < std::max<std::size_t>(min_pairs, 1)) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
  std::nth_element(offsets.begin(), mid, offsets.end());
  return *mid;
}

}  // namespace steadymap::internal
