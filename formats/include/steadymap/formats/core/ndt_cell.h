#pragma once
// An NDT-OM cell: sufficient statistics of the points that fell in it (N, mean, scatter), its
// occupancy log-odds and how many of its points came from each dynamic class. Mean and covariance
// are derived, so merging two cells is exact (Stoyanov et al. 2013; CONVENTIONS §3).
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/dynamic_class.h"

namespace steadymap {

/// 56 bytes: compact enough for tens of millions of cells in a hash map.
struct NdtCell {
  std::uint32_t n = 0;                       ///< Points fused into the cell.
  float log_odds = 0.0f;                     ///< Occupancy log-odds (> 0: occupied).
  std::array<float, 3> mean{};               ///< Mean of the points minus the cell centre [m, world axes].
  std::array<float, 6> scatter{};            ///< Σ (p − mean)(p − mean)ᵀ, upper triangle xx xy xz yy yz zz [m²].
  std::array<std::uint32_t, 3> class_points{};  ///< Points per dynamic class (S, E, D).

  /// Mean relative to the cell centre. Stored relative so that float keeps ~1e-8 m precision
  /// anywhere in a 10 km map and merges stay exact.
  Eigen::Vector3d mean_vector() const { return {mean[0], mean[1], mean[2]}; }
  /// Mean in the world frame, given the cell's key and the voxel size.
  Eigen::Vector3d mean_world(const CellKey& key, double voxel_size) const { return cell_center(key, voxel_size) + mean_vector(); }
  Eigen::Matrix3d scatter_matrix() const;
  void set_mean(const Eigen::Vector3d& m);
  void set_scatter(const Eigen::Matrix3d& s);
  friend bool operator==(const NdtCell& a, const NdtCell& b) {
    return a.n == b.n && a.log_odds == b.log_odds && a.mean == b.mean && a.scatter == b.scatter &&
           a.class_points == b.class_points;
  }
  friend bool operator!=(const NdtCell& a, const NdtCell& b) { return !(a == b); }
};

/// Statistics of a batch of points, accumulated in double precision relative to a reference point
/// (the cell centre) so that large world coordinates lose no precision.
class PointBatch {
 public:
  explicit PointBatch(const Eigen::Vector3d& reference = Eigen::Vector3d::Zero()) : reference_(reference) {}
  void add(const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - reference_;
    ++n_;
    sum_ += d;
    sum_sq_ += d * d.transpose();
  }
  std::uint32_t n() const { return n_; }
  Eigen::Vector3d mean() const { return reference_ + sum_ / n_; }
  /// Mean minus the reference point (the cell centre): what NdtCell stores.
  Eigen::Vector3d mean_offset() const { return sum_ / n_; }
  /// Σ (p − mean)(p − mean)ᵀ.
  Eigen::Matrix3d scatter() const { return sum_sq_ - sum_ * sum_.transpose() / n_; }

 private:
  Eigen::Vector3d reference_;
  std::uint32_t n_ = 0;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq_ = Eigen::Matrix3d::Zero();
};

/// Fuses n_b points with mean m_b (relative to the cell centre) and scatter S_b into `cell` (exact):
/// S = S_a + S_b + n_a n_b / (n_a + n_b) · (m_a − m_b)(m_a − m_b)ᵀ. Occupancy and class counts untouched.
void merge_statistics(NdtCell* cell, std::uint32_t n_b, const Eigen::Vector3d& mean_b, const Eigen::Matrix3d& scatter_b);
/// Fuses cell b into a: statistics, class counts and log-odds (summed).
void merge_cells(NdtCell* a, const NdtCell& b);

/// How a cell's statistics become a usable Gaussian.
struct GaussianParams {
  std::uint32_t min_points = 5;        ///< Fewer points: no Gaussian (3 in NDT-OM, 6 in PCL, 5 in beluga).
  double min_eigen_ratio = 0.01;       ///< Eigenvalues below ratio · λ_max are raised to it (PCL: 0.01).
};

/// Mean (relative to the cell centre, like NdtCell::mean) and regularised covariance (scatter / (N − 1)) of a cell. False when the cell has too few
/// points, a non-positive largest eigenvalue, or non-finite values: such a cell has no Gaussian.
bool cell_gaussian(const NdtCell& cell, const GaussianParams& params, Eigen::Vector3d* mean, Eigen::Matrix3d* covariance);

/// Regularises a covariance in place as above; false when it cannot be made positive definite.
bool regularize_covariance(Eigen::Matrix3d* covariance, double min_eigen_ratio);

}  // namespace steadymap
