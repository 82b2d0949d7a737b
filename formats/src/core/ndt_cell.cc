#include "steadymap/formats/core/ndt_cell.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace steadymap {

Eigen::Matrix3d NdtCell::scatter_matrix() const {
  Eigen::Matrix3d s;
  s << scatter[0], scatter[1], scatter[2],  //
      scatter[1], scatter[3], scatter[4],   //
      scatter[2], scatter[4], scatter[5];
  return s;
}

void NdtCell::set_mean(const Eigen::Vector3d& m) {
  for (int i = 0; i < 3; ++i) mean[i] = static_cast<float>(m[i]);
}

void NdtCell::set_scatter(const Eigen::Matrix3d& s) {
  scatter = {static_cast<float>(s(0, 0)), static_cast<float>(s(0, 1)), static_cast<float>(s(0, 2)),
             static_cast<float>(s(1, 1)), static_cast<float>(s(1, 2)), static_cast<float>(s(2, 2))};
}

void merge_statistics(NdtCell* cell, std::uint32_t n_b, const Eigen::Vector3d& mean_b, const Eigen::Matrix3d& scatter_b) {
  if (n_b == 0) return;
  if (cell->n == 0) {
    cell->n = n_b;
    cell->set_mean(mean_b);
    cell->set_scatter(scatter_b);
    return;
  }
  const double n_a = cell->n, nb = n_b, n = n_a + nb;
  const Eigen::Vector3d mean_a = cell->mean_vector();
  const Eigen::Vector3d d = mean_a - mean_b;
  cell->set_scatter(cell->scatter_matrix() + scatter_b + (n_a * nb / n) * d * d.transpose());
  cell->set_mean((n_a * mean_a + nb * mean_b) / n);
  cell->n += n_b;
}

void merge_cells(NdtCell* a, const NdtCell& b) {
  merge_statistics(a, b.n, b.mean_vector(), b.scatter_matrix());
  a->log_odds += b.log_odds;
  for (int c = 0; c < kNumDynamicClasses; ++c) a->class_points[c] += b.class_points[c];
}

bool regularize_covariance(Eigen::Matrix3d* covariance, double min_eigen_ratio) {
  if (!covariance->allFinite()) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(*covariance);
  Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  const double lambda_max = lambda[2];
  if (!(lambda_max > 0.0)) return false;
  const double floor = lambda_max * min_eigen_ratio;
  for (int i = 0; i < 3; ++i) lambda[i] = std::max(lambda[i], floor);
  *covariance = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
  return true;
}

bool cell_gaussian(const NdtCell& cell, const GaussianParams& params, Eigen::Vector3d* mean, Eigen::Matrix3d* covariance) {
  if (cell.n < params.min_points || cell.n < 2) return false;
  *mean = cell.mean_vector();
  *covariance = cell.scatter_matrix() / static_cast<double>(cell.n - 1);
  return mean->allFinite() && regularize_covariance(covariance, params.min_eigen_ratio);
}

}  // namespace steadymap
