#include "steadymap/ndt_om/free_space.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace steadymap {

bool prepare_ray_gaussian(const NdtCell& stats, float log_odds, const CellKey& key, double voxel_size,
                          const GaussianParams& params, RayGaussian* out) {
  if (!(log_odds > 0.0f) || stats.n < params.min_points || stats.n < 2) return false;
  const Eigen::Matrix3d cov = stats.scatter_matrix() / static_cast<double>(stats.n - 1);
  if (!cov.allFinite()) return false;
  // Closed-form 3×3 eigen decomposition: this runs for every Gaussian cell a scan's rays cross.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  Eigen::Vector3d lambda = eig.eigenvalues();
  const double lambda_max = lambda.maxCoeff();
  if (!(lambda_max > 0.0)) return false;
  const double floor = lambda_max * params.min_eigen_ratio;
  for (int i = 0; i < 3; ++i) lambda[i] = 1.0 / std::max(lambda[i], floor);
  out->information = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
  out->mean_world = stats.mean_world(key, voxel_size);
  return out->information.allFinite() && out->mean_world.allFinite();
}

double gaussian_free_update(const RayGaussian& g, const Eigen::Vector3d& origin_world, const Eigen::Vector3d& end_world,
                            const OccupancyParams& params) {
  const Eigen::Vector3d ray = end_world - origin_world;
  const double length = ray.norm();
  if (!(length > 0.0)) return 0.0;
  const Eigen::Vector3d u = ray / length;
  // Maximum of the Gaussian along the segment: minimise (o + t u − μ)ᵀ P (o + t u − μ), t ∈ [0, L].
  const Eigen::Vector3d Pu = g.information * u;
  const double uPu = u.dot(Pu);
  double t = uPu > 0.0 ? Pu.dot(g.mean_world - origin_world) / uPu : 0.0;
  t = std::clamp(t, 0.0, length);
  const Eigen::Vector3d x = origin_world + t * u;
  const Eigen::Vector3d dx = x - g.mean_world;
  double lik = std::exp(-0.5 * dx.dot(g.information * dx));
  const double d_end = length - t;  // |x* − end|
  const double sigma = params.sensor_noise + t / params.range_noise_divisor;
  lik *= 1.0 - std::exp(-0.5 * d_end * d_end / (sigma * sigma));
  if (lik < params.free_lik_min) return 0.0;
  const double l = params.free_lik_scale * lik + 0.5;
  return std::log((1.0 - l) / l);
}

}  // namespace steadymap
