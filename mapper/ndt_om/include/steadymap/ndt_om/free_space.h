#pragma once
// The NDT-OM occupancy update of a cell that a ray crosses (Saarinen et al. 2013; CONVENTIONS §3),
// with the constants of formats' OccupancyParams.
//  - Cell without a usable Gaussian (no points, fewer than GaussianParams::min_points, degenerate,
//    or log-odds ≤ 0): miss_log_odds_empty (−0.2) per ray.
//  - Cell with a Gaussian N(μ, Σ): x* = the point of the ray segment where the Gaussian is largest,
//    lik = exp(−½ (x*−μ)ᵀΣ⁻¹(x*−μ)), discounted by how likely x* is the ray's own end:
//    lik ·= 1 − exp(−½ d²/σ²), d = |x* − end|, σ = sensor_noise + |x* − origin| / range_noise_divisor.
//    lik < free_lik_min: no change; otherwise add log((1 − l′)/l′), l′ = free_lik_scale·lik + 0.5
//    (between log(0.4/0.6) = −0.405 and log(0.485/0.515) = −0.060 with the defaults).
#include <Eigen/Core>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {

/// A cell's Gaussian prepared for ray tests.
struct RayGaussian {
  Eigen::Vector3d mean_world = Eigen::Vector3d::Zero();       ///< μ [m, world].
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  ///< Σ⁻¹ of the regularised covariance [1/m²].
};

/// Prepares the Gaussian of a cell (key in the world lattice of voxel_size). False when the cell
/// has no usable Gaussian: too few points, degenerate, or log_odds ≤ 0 (occupancy ≤ 0 drops the
/// Gaussian, CONVENTIONS §3).
bool prepare_ray_gaussian(const NdtCell& stats, float log_odds, const CellKey& key, double voxel_size,
                          const GaussianParams& params, RayGaussian* out);

/// Log-odds change (≤ 0) that one ray from origin_world to end_world (the measured point, world
/// frame) makes in a cell with Gaussian g. The segment is the whole ray, origin to end.
double gaussian_free_update(const RayGaussian& g, const Eigen::Vector3d& origin_world, const Eigen::Vector3d& end_world,
                            const OccupancyParams& params);

}  // namespace steadymap
