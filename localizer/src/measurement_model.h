#pragma once
// The NDT-MCL measurement model (Saarinen et al. 2013; CONVENTIONS §4). For a particle with pose T
// and each scan cell (m, C): the map cell at T·m (optionally also its face neighbours) with mean μ
// and covariance Σ gives l = Δᵀ(Σ + R C Rᵀ)⁻¹Δ, Δ = μ − T·m. D2D: score = 1 + Σ (d3 + d4·exp(−d2·l/2)),
// log-weight += log(score). Normalised log-likelihood: log-weight += β/K · Σ −½·min(l, l_max).
#include <cstdint>
#include <limits>
#include <vector>

#include "motion_model.h"
#include "steadymap/localizer/ndt_map_view.h"
#include "steadymap/localizer/ndt_mcl_config.h"
#include "score_kernel.h"
#include "steadymap/localizer/scan_ndt.h"

namespace steadymap::internal {

class CellBricks;

/// A scan cell rotated by the shared roll and pitch and lifted to the vehicle's z, so that a
/// particle only adds its yaw rotation and its (x, y).
struct PreparedScanCell {
  double ax = 0, ay = 0, az = 0;                  ///< R_rp·m + (0, 0, z) [m]
  double cxx = 0, cxy = 0, cxz = 0, cyy = 0, cyz = 0, czz = 0;  ///< R_rp·C·R_rpᵀ [m²]
};

std::vector<PreparedScanCell> prepare_scan(const std::vector<ScanCell>& cells, const SharedAttitude& attitude);

/// A particle's fit to one scan.
struct ParticleFit {
  double log_weight_increment = 0.0;
  std::uint32_t inliers = 0;  ///< Scan cells whose best pair has l < inlier_mahalanobis.
};

class MeasurementModel {
 public:
  /// `map` must outlive the model and must not be prepared while score() runs. `coarse`: score
  /// against the map's coarse level (the scan must then be built at coarse_voxel_size()).
  MeasurementModel(const MeasurementConfig& config, const NdtMapView& map, bool coarse);
  /// Fits of n particles (x, y [m], yaw [rad], world frame) to the prepared scan. A finite
  /// covariance_yaw [rad] rotates the scan covariances by that yaw for every particle instead of by
  /// its own (the means still use each particle's yaw): for a converged cloud the difference is
  /// negligible, and (Σ_map + R·C·Rᵀ)⁻¹ is then shared by the particles that hit the same map cell.
  void score(const double* x, const double* y, const double* yaw, std::size_t n,
             const std::vector<PreparedScanCell>& cells, ParticleFit* fits,
             double covariance_yaw = std::numeric_limits<double>::quiet_NaN()) const;
  /// Fit of one particle.
  ParticleFit score(double x, double y, double yaw, const std::vector<PreparedScanCell>& cells) const {
    ParticleFit fit;
    score(&x, &y, &yaw, 1, cells, &fit);
    return fit;
  }

 private:
  static constexpr std::size_t kBlock = PairLanes::kMax;
  /// Per-particle accumulators of one block, and the pairs of the scan cell being scored.
  struct BlockState {
    alignas(32) double x[kBlock];  ///< the particles' x [m]
    alignas(32) double y[kBlock];  ///< y [m]
    alignas(32) double c[kBlock];  ///< cos of the particles' yaw
    alignas(32) double s[kBlock];  ///< sin
    alignas(32) double d2d[kBlock];
    double loglik[kBlock];
    std::uint32_t inliers[kBlock];
    CellPlaces places;
    PairLanes pairs;
  };
  void score_block(const double* x, const double* y, const double* yaw, std::size_t n,
                   const std::vector<PreparedScanCell>& cells, ParticleFit* fits, double covariance_yaw) const;
  /// The fast path of MapNeighbours::kContaining for one scan cell and a block of particles;
  /// c_shared: the scan covariance rotated once for all particles, or nullptr.
  void score_cell_containing(const PreparedScanCell& p, std::size_t n, const double* c_shared, BlockState* b) const;
  static void set_no_pair(std::size_t j, PairLanes* pairs);
  static void rotate_covariance(const PreparedScanCell& p, double c, double s, double* out);
  void account(double best_l, std::size_t i, BlockState* b) const;
  /// l of the best pair and Σ over pairs of the D2D term, for one transformed scan cell.
  void match_cell(const Eigen::Vector3d& q, const double* c_rot, double* best_l, double* d2d_sum) const;

  MeasurementConfig config_;
  const NdtMapView& map_;
  double voxel_, inv_voxel_;
  bool d2d_;
  const FlatTable<MapGaussian>& table_;  ///< Of the level scored; rebuilt in place by prepare().
  const CellBricks& bricks_;             ///< The same cells for the containing-cell lookups; likewise.
  std::vector<CellKey> offsets_;
  LocateLanesFn locate_lanes_;  ///< Likewise.
  ScoreLanesFn score_lanes_;  ///< The widest kernel this CPU runs (score_kernel.h); all give the same bits.
};

}  // namespace steadymap::internal
