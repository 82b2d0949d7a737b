#include "measurement_model.h"

#include "score_math.h"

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
      table_(map.table(coarse)) {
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
  for (std::size_t i = 0; i < n; ++i) {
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
      score_cell_containing(p, x, y, n, shared ? c_shared : nullptr, &b);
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

inline void MeasurementModel::add_pair(double l, std::size_t i, BlockState* b, double* best_l) const {
  if (!std::isfinite(l)) return;
  *best_l = std::min(*best_l, l);
  if (d2d_) b->d2d[i] += config_.d3 + config_.d4 * exp_non_positive(-0.5 * config_.d2 * l);
}

void MeasurementModel::score_cell_containing(const PreparedScanCell& p, const double* x, const double* y, std::size_t n,
                                             const double* c_shared, BlockState* b) const {
  // Cell indices are taken in the packed key's offset form u = k + kPackLimit, which is positive
  // inside the packable range, so that floor is a plain truncation and the key needs no further offset.
  constexpr double kOffset = kPackLimit;
  constexpr double kLow = 2.0, kHigh = 2.0 * kPackLimit - 2.0;  // keys stay packable
  const MapGaussian* g[kBlock];
  double dx[kBlock], dy[kBlock];
  const double uz_real = p.az * inv_voxel_ + kOffset;
  if (!(uz_real > kLow && uz_real < kHigh)) {
    for (std::size_t i = 0; i < n; ++i) account(std::numeric_limits<double>::infinity(), i, b);
    return;
  }
  // Signed 64-bit: x86-64 converts int64 ↔ double in one instruction, unsigned in several.
  const auto uz = static_cast<std::int64_t>(uz_real);
  const double dz = (static_cast<double>(uz) - kOffset + 0.5) * voxel_ - p.az;
  for (std::size_t i = 0; i < n; ++i) {  // lookups
    const double qx = b->c[i] * p.ax - b->s[i] * p.ay + x[i], qy = b->s[i] * p.ax + b->c[i] * p.ay + y[i];
    const double ux_real = qx * inv_voxel_ + kOffset, uy_real = qy * inv_voxel_ + kOffset;
    g[i] = nullptr;
    if (!(ux_real > kLow && ux_real < kHigh && uy_real > kLow && uy_real < kHigh)) continue;
    const auto ux = static_cast<std::int64_t>(ux_real), uy = static_cast<std::int64_t>(uy_real);
    g[i] = table_.find(static_cast<std::uint64_t>((ux << 42) | (uy << 21) | uz));  // pack_key of the cell key
    dx[i] = (static_cast<double>(ux) - kOffset + 0.5) * voxel_ - qx;  // cell centre − q; the mean offset is added below
    dy[i] = (static_cast<double>(uy) - kOffset + 0.5) * voxel_ - qy;
  }
  // With c_shared, M⁻¹ depends on the map cell only: a few recent ones are kept (a converged
  // cloud sends each scan cell into one to four map cells).
  constexpr int kCache = 4;
  const MapGaussian* cached[kCache] = {nullptr, nullptr, nullptr, nullptr};
  double cached_inv[kCache][6];
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {  // arithmetic
    double best_l = std::numeric_limits<double>::infinity();
    if (const MapGaussian* m = g[i]) {
      const double* inv = nullptr;
      for (int e = 0; c_shared && e < kCache; ++e) {
        if (cached[e] == m) inv = cached_inv[e];
      }
      if (!inv) {
        double c_rot[6];
        if (!c_shared) rotate_covariance(p, b->c[i], b->s[i], c_rot);
        const double* c = c_shared ? c_shared : c_rot;
        const double cov[6] = {m->cov[0] + c[0], m->cov[1] + c[1], m->cov[2] + c[2],
                               m->cov[3] + c[3], m->cov[4] + c[4], m->cov[5] + c[5]};
        inverse_sym(cov, cached_inv[next]);
        cached[next] = m;
        inv = cached_inv[next];
        next = (next + 1) % kCache;
      }
      add_pair(quadratic(inv, dx[i] + m->mean[0], dy[i] + m->mean[1], dz + m->mean[2]), i, b, &best_l);
    }
    account(best_l, i, b);
  }
}


}  // namespace steadymap::internal
