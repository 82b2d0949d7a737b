#include "measurement_model.h"

#include "score_math.h"
#include "cell_bricks.h"
#include "score_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace steadymap::internal {
namespace {

/// Δᵀ M⁻¹ Δ for symmetric positive definite M (upper triangle m).
inline double mahalanobis_sq(const double* m, const Eigen::Vector3d& d) {
  double inv[6] = {0, 0, 0, 0, 0, 0};
  inverse_sym(m, inv);
  return quadratic(inv, d.x(), d.y(), d.z());
}

}  // namespace

std::vector<PreparedScanCell> prepare_scan(const std::vector<ScanCell>& cells, const SharedAttitude& attitude) {
  const Eigen::Matrix3d R = attitude.rotation();
  std::vector<PreparedScanCell> out;
  out.reserve(cells.size());
  for (const ScanCell& c : cells) {
    const Eigen::Vector3d a = R * c.mean_vehicle;
    const Eigen::Matrix3d C = R * c.cov_vehicle * R.transpose();
    out.push_back({a.x(), a.y(), a.z() + attitude.z, C(0, 0), C(0, 1), C(0, 2), C(1, 1), C(1, 2), C(2, 2)});
  }
  return out;
}

MeasurementModel::MeasurementModel(const MeasurementConfig& config, const NdtMapView& map, bool coarse)
    : config_(config),
      map_(map),
      voxel_(coarse ? map.coarse_voxel_size() : map.voxel_size()),
      inv_voxel_(1.0 / voxel_),
      d2d_(config.model == ScoreModel::kD2dNdtMcl),
      table_(map.table(coarse)),
      bricks_(map.bricks(coarse)),
      locate_lanes_(locate_lanes_for_this_cpu()),
      score_lanes_(score_lanes_for_this_cpu()) {
  offsets_.push_back({0, 0, 0});
  if (config.neighbours == MapNeighbours::kFaces) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        CellKey k;
        (axis == 0 ? k.x : axis == 1 ? k.y : k.z) = sign;
        offsets_.push_back(k);
      }
    }
  }
}

void MeasurementModel::rotate_covariance(const PreparedScanCell& p, double c, double s, double* out) {
  // R_z(yaw)·C·R_z(yaw)ᵀ in closed form (upper triangle xx xy xz yy yz zz).
  const double cc = c * c, ss = s * s, cs = c * s;
  out[0] = cc * p.cxx - 2.0 * cs * p.cxy + ss * p.cyy;
  out[1] = cs * (p.cxx - p.cyy) + (cc - ss) * p.cxy;
  out[2] = c * p.cxz - s * p.cyz;
  out[3] = ss * p.cxx + 2.0 * cs * p.cxy + cc * p.cyy;
  out[4] = s * p.cxz + c * p.cyz;
  out[5] = p.czz;
}

inline void MeasurementModel::account(double best_l, std::size_t i, BlockState* b) const {
  if (best_l < config_.inlier_mahalanobis) ++b->inliers[i];
  b->loglik[i] += -0.5 * std::min(best_l, config_.loglik_max_mahalanobis);
}

void MeasurementModel::match_cell(const Eigen::Vector3d& q, const double* c_rot, double* best_l, double* d2d_sum) const {
  const double tx = q.x() * inv_voxel_, ty = q.y() * inv_voxel_, tz = q.z() * inv_voxel_;
  constexpr double kLimit = kPackLimit - 2;  // keys of the cell and its neighbours stay packable
  if (!(std::abs(tx) < kLimit && std::abs(ty) < kLimit && std::abs(tz) < kLimit)) return;
  const CellKey base{fast_floor(tx), fast_floor(ty), fast_floor(tz)};
  for (const CellKey& o : offsets_) {
    const CellKey k{base.x + o.x, base.y + o.y, base.z + o.z};
    const MapGaussian* g = table_.find(pack_key(k));
    if (!g) continue;
    const Eigen::Vector3d delta = cell_center(k, voxel_) + Eigen::Vector3d(g->mean[0], g->mean[1], g->mean[2]) - q;
    const double m[6] = {g->cov[0] + c_rot[0], g->cov[1] + c_rot[1], g->cov[2] + c_rot[2],
                         g->cov[3] + c_rot[3], g->cov[4] + c_rot[4], g->cov[5] + c_rot[5]};
    const double l = mahalanobis_sq(m, delta);
    if (!std::isfinite(l)) continue;
    *best_l = std::min(*best_l, l);
    if (d2d_) *d2d_sum += config_.d3 + config_.d4 * exp_non_positive(-0.5 * config_.d2 * l);
  }
}

void MeasurementModel::score(const double* x, const double* y, const double* yaw, std::size_t n,
                             const std::vector<PreparedScanCell>& cells, ParticleFit* fits, double covariance_yaw) const {
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    score_block(x + begin, y + begin, yaw + begin, std::min(kBlock, n - begin), cells, fits + begin, covariance_yaw);
  }
}

// Scan cells in the outer loop and particles in the inner one: the particles of a converged cloud
// look up the same few map cells one after the other, which stay in cache. Per scan cell, the
// lookups of the whole block run first and the arithmetic after, so that the independent pairs
// overlap in the pipeline. Each particle still sums over the cells in scan order, so its result
// does not depend on the blocking.
void MeasurementModel::score_block(const double* x, const double* y, const double* yaw, std::size_t n,
                                   const std::vector<PreparedScanCell>& cells, ParticleFit* fits,
                                   double covariance_yaw) const {
  const bool shared = std::isfinite(covariance_yaw);
  const double c0 = std::cos(covariance_yaw), s0 = std::sin(covariance_yaw);
  BlockState b;
  for (std::size_t i = n; i < kBlock; ++i) b.x[i] = b.y[i] = b.s[i] = 0.0, b.c[i] = 1.0;  // lanes past the particles
  for (std::size_t i = 0; i < n; ++i) {
    b.x[i] = x[i];
    b.y[i] = y[i];
    b.c[i] = std::cos(yaw[i]);
    b.s[i] = std::sin(yaw[i]);
    b.d2d[i] = 1.0;
    b.loglik[i] = 0.0;
    b.inliers[i] = 0;
  }
  for (const PreparedScanCell& p : cells) {
    if (offsets_.size() == 1) {
      double c_shared[6];
      if (shared) rotate_covariance(p, c0, s0, c_shared);
      score_cell_containing(p, n, shared ? c_shared : nullptr, &b);
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double ci = b.c[i], si = b.s[i];
      const Eigen::Vector3d q(ci * p.ax - si * p.ay + x[i], si * p.ax + ci * p.ay + y[i], p.az);
      double c_rot[6];
      rotate_covariance(p, ci, si, c_rot);
      double best_l = std::numeric_limits<double>::infinity();
      match_cell(q, c_rot, &best_l, &b.d2d[i]);
      account(best_l, i, &b);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    fits[i].inliers = b.inliers[i];
    fits[i].log_weight_increment = d2d_ ? std::log(b.d2d[i])
                                   : cells.empty() ? 0.0
                                                   : config_.loglik_scale * b.loglik[i] / static_cast<double>(cells.size());
  }
}

void MeasurementModel::score_cell_containing(const PreparedScanCell& p, std::size_t n, const double* c_shared,
                                             BlockState* b) const {
  // Cell indices are taken in the packed key's offset form u = k + kPackLimit, which is positive
  // inside the packable range, so that floor is a plain truncation and the key needs no further offset.
  constexpr double kOffset = kPackLimit;
  constexpr double kLow = 2.0, kHigh = 2.0 * kPackLimit - 2.0;  // keys stay packable
  const double uz_real = p.az * inv_voxel_ + kOffset;
  if (!(uz_real > kLow && uz_real < kHigh)) {
    for (std::size_t i = 0; i < n; ++i) account(std::numeric_limits<double>::infinity(), i, b);
    return;
  }
  // Signed 64-bit: x86-64 converts int64 ↔ double in one instruction, unsigned in several.
  const auto uz = static_cast<std::int64_t>(uz_real);
  const double dz = (static_cast<double>(uz) - kOffset + 0.5) * voxel_ - p.az;
  PairLanes& pairs = b->pairs;
  // Where the block's particles put the scan cell (vectorised, score_kernel.h), then lookups one
  // particle after the other: a particle in the same map cell as the one before (the copies of a
  // resampled parent, a converged cloud) takes its cell without a second lookup. The particles
  // with a pair go to the kernel's lanes, one after the other.
  CellPlaces& at = b->places;
  const std::size_t located = (n + kLaneMultiple - 1) / kLaneMultiple * kLaneMultiple;
  locate_lanes_(LocateConstants{p.ax, p.ay, inv_voxel_, voxel_}, b->x, b->y, b->c, b->s, located, &at);
  std::uint64_t last_key = kEmptyPackedKey;
  const MapGaussian* last = nullptr;
  std::uint8_t with_pair[kBlock];
  std::size_t pairs_n = 0;
  const bool dense = bricks_.dense();
  for (std::size_t i = 0; i < n; ++i) {
    if (!at.inside[i]) continue;
    const std::int64_t ux = at.ux[i], uy = at.uy[i];
    const auto key = static_cast<std::uint64_t>((ux << 42) | (uy << 21) | uz);  // pack_key of the cell key
    if (key != last_key) {
      last = dense ? bricks_.find(ux, uy, uz) : table_.find(key);
      last_key = key;
    }
    const MapGaussian* m = last;
    if (!m) continue;
    const std::size_t j = pairs_n++;
    with_pair[j] = static_cast<std::uint8_t>(i);
    for (int k = 0; k < 6; ++k) pairs.cov[k][j] = m->cov[k];
    // Δ = cell centre + mean offset − q, summed in the order of the scalar formula.
    pairs.dx[j] = at.dx[i] + m->mean[0];
    pairs.dy[j] = at.dy[i] + m->mean[1];
    pairs.dz[j] = dz + m->mean[2];
    pairs.c[j] = b->c[i];
    pairs.s[j] = b->s[i];
  }
  double best_l[kBlock];
  for (std::size_t i = 0; i < n; ++i) best_l[i] = std::numeric_limits<double>::infinity();
  if (pairs_n > 0) {
    const std::size_t lanes = (pairs_n + kLaneMultiple - 1) / kLaneMultiple * kLaneMultiple;
    for (std::size_t j = pairs_n; j < lanes; ++j) set_no_pair(j, &pairs);
    const KernelConstants k{p.cxx, p.cxy, p.cxz, p.cyy, p.cyz, p.czz, c_shared, d2d_, -0.5 * config_.d2, config_.d3, config_.d4};
    double term[kBlock], lane_l[kBlock];
    score_lanes_(k, pairs, lanes, term, lane_l);
    for (std::size_t j = 0; j < pairs_n; ++j) {
      const std::size_t i = with_pair[j];
      best_l[i] = lane_l[j];
      if (d2d_ && lane_l[j] < std::numeric_limits<double>::infinity()) b->d2d[i] += term[j];  // add_pair
    }
  }
  for (std::size_t i = 0; i < n; ++i) account(best_l[i], i, b);
}

void MeasurementModel::set_no_pair(std::size_t j, PairLanes* pairs) {
  static constexpr double kIdentity[6] = {1, 0, 0, 1, 0, 1};
  for (int k = 0; k < 6; ++k) pairs->cov[k][j] = kIdentity[k];
  pairs->dx[j] = pairs->dy[j] = pairs->dz[j] = 0.0;
  pairs->c[j] = 1.0;
  pairs->s[j] = 0.0;
}

}  // namespace steadymap::internal
