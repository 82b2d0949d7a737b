#pragma once
// A scan as an NDT: its points (vehicle frame) voxelised at the map resolution, one Gaussian per
// cell with enough points (the same statistics and regularisation as the map's cells).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/flat_table.h"

namespace steadymap {

/// One scan cell, vehicle frame.
struct ScanCell {
  Eigen::Vector3d mean_vehicle = Eigen::Vector3d::Zero();  ///< [m, vehicle frame].
  Eigen::Matrix3d cov_vehicle = Eigen::Matrix3d::Zero();   ///< Regularised covariance [m², vehicle frame].
  std::uint32_t n = 0;                                     ///< Points in the cell.
  /// A horizontal plane (the flattest axis within ~25° of the vehicle's z, e.g. the road): it
  /// matches the map at any xy offset, so it says nothing about x, y.
  bool horizontal = false;
};

/// Counts of one build, so that nothing is dropped silently.
struct ScanNdtStats {
  std::size_t points = 0;            ///< Points given.
  std::size_t points_non_finite = 0; ///< Points with a NaN or infinite coordinate (not used).
  std::size_t points_out_of_range = 0;  ///< Points beyond the key range (±600 km at 0.6 m; not used).
  std::size_t cells = 0;             ///< Occupied scan cells.
  std::size_t cells_with_enough_points = 0;  ///< Of those, with ≥ min_points.
  std::size_t cells_used = 0;  ///< After subsampling to max_cells, with a valid covariance.
};

class ScanNdtBuilder {
 public:
  /// voxel_size [m]: the map's; cells need min_points points; eigenvalues are floored at
  /// min_eigen_ratio · λmax (formats regularize_covariance).
  ScanNdtBuilder(double voxel_size, std::uint32_t min_points, double min_eigen_ratio);

  /// Builds the NDT of the points (3 × N, vehicle frame, metres). Cells with ≥ min_points come out
  /// sorted by key; if there are more than max_cells (0: no limit), every (total / max_cells)-th
  /// is kept. Cells whose covariance cannot be regularised (all points identical) are dropped.
  /// The returned reference stays valid until the next build().
  const std::vector<ScanCell>& build(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle, std::size_t max_cells,
                                     ScanNdtStats* stats);
  /// After build(): the point means (vehicle frame) of coarser cells of factor³ of its voxels
  /// (edge factor · voxel_size), those with ≥ min_points points, ordered by first hit. No
  /// Gaussians and no second pass over the points. The reference stays valid until the next call.
  const std::vector<Eigen::Vector3d>& merged_means(int factor, std::uint32_t min_points);

 private:
  struct Accumulator {
    std::uint64_t key = 0;
    CellKey cell;
    std::uint32_t n = 0;
    std::array<double, 3> sum;     ///< Σ (p − centre)
    std::array<double, 6> sum_sq;  ///< Σ (p − centre)(p − centre)ᵀ, upper triangle xx xy xz yy yz zz
  };
  void accumulate(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle, ScanNdtStats* stats);
  bool to_gaussian(const Accumulator& a, ScanCell* c) const;

  double voxel_size_;
  std::uint32_t min_points_;
  double min_eigen_ratio_;
  FlatTable<std::uint32_t> index_;  ///< packed key → position in accumulators_
  std::vector<Accumulator> accumulators_;
  std::vector<std::uint32_t> candidates_;  ///< Accumulators with enough points, in key order.
  std::vector<ScanCell> cells_;
  struct MeanAccumulator {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();  ///< Σ p (vehicle frame)
    std::uint32_t n = 0;
  };
  FlatTable<std::uint32_t> merged_index_;  ///< packed coarse key → position in merged_
  std::vector<MeanAccumulator> merged_;
  std::vector<Eigen::Vector3d> means_;
};

}  // namespace steadymap
