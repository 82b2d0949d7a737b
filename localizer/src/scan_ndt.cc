#include "steadymap/localizer/scan_ndt.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {

ScanNdtBuilder::ScanNdtBuilder(double voxel_size, std::uint32_t min_points, double min_eigen_ratio)
    : voxel_size_(voxel_size), min_points_(std::max<std::uint32_t>(min_points, 2)), min_eigen_ratio_(min_eigen_ratio) {}

void ScanNdtBuilder::accumulate(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle, ScanNdtStats* stats) {
  accumulators_.clear();
  index_.reset(static_cast<std::size_t>(points_vehicle.cols()));  // keeps its storage when large enough
  const double inv = 1.0 / voxel_size_;
  constexpr double kLimit = kPackLimit - 1;
  std::uint64_t last_key = kEmptyPackedKey;
  std::uint32_t last_slot = 0;
  for (Eigen::Index i = 0; i < points_vehicle.cols(); ++i) {
    const Eigen::Vector3d p = points_vehicle.col(i).cast<double>();
    if (!p.allFinite()) {
      ++stats->points_non_finite;
      continue;
    }
    const Eigen::Vector3d t = p * inv;
    if (!(t.cwiseAbs().maxCoeff() < kLimit)) {
      ++stats->points_out_of_range;
      continue;
    }
    const CellKey k{fast_floor(t.x()), fast_floor(t.y()), fast_floor(t.z())};
    const std::uint64_t packed = pack_key(k);
    if (packed != last_key) {  // consecutive points of a ring often share a cell
      bool inserted = false;
      std::uint32_t* slot = index_.find_or_insert(packed, &inserted);
      if (inserted) {
        *slot = static_cast<std::uint32_t>(accumulators_.size());
        accumulators_.push_back(Accumulator{packed, k, 0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}});
      }
      last_key = packed;
      last_slot = *slot;
    }
    Accumulator& a = accumulators_[last_slot];
    const double dx = p.x() - (k.x + 0.5) * voxel_size_, dy = p.y() - (k.y + 0.5) * voxel_size_,
                 dz = p.z() - (k.z + 0.5) * voxel_size_;
    ++a.n;
    a.sum[0] += dx, a.sum[1] += dy, a.sum[2] += dz;
    a.sum_sq[0] += dx * dx, a.sum_sq[1] += dx * dy, a.sum_sq[2] += dx * dz;
    a.sum_sq[3] += dy * dy, a.sum_sq[4] += dy * dz, a.sum_sq[5] += dz * dz;
  }
}

bool ScanNdtBuilder::to_gaussian(const Accumulator& a, ScanCell* c) const {
  c->n = a.n;
  const Eigen::Vector3d sum(a.sum[0], a.sum[1], a.sum[2]);
  Eigen::Matrix3d sum_sq;
  sum_sq << a.sum_sq[0], a.sum_sq[1], a.sum_sq[2], a.sum_sq[1], a.sum_sq[3], a.sum_sq[4], a.sum_sq[2], a.sum_sq[4], a.sum_sq[5];
  c->cov_vehicle = (sum_sq - sum * sum.transpose() / a.n) / static_cast<double>(a.n - 1);
  c->mean_vehicle = cell_center(a.cell, voxel_size_) + sum / a.n;
  if (!regularize_covariance(&c->cov_vehicle, min_eigen_ratio_)) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c->cov_vehicle);
  c->horizontal = std::abs(eig.eigenvectors()(2, 0)) > 0.9;  // eigenvalues ascending: column 0 is the normal
  return true;
}

const std::vector<ScanCell>& ScanNdtBuilder::build(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle,
                                                   std::size_t max_cells, ScanNdtStats* stats) {
  *stats = ScanNdtStats{};
  stats->points = static_cast<std::size_t>(points_vehicle.cols());
  accumulate(points_vehicle, stats);
  stats->cells = accumulators_.size();
  // Candidates: enough points. Sorted by key, subsampled evenly, and only then turned into
  // Gaussians (the eigen-decomposition is the expensive part); degenerate ones are dropped.
  candidates_.clear();
  for (std::size_t i = 0; i < accumulators_.size(); ++i) {
    if (accumulators_[i].n >= min_points_) candidates_.push_back(static_cast<std::uint32_t>(i));
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return accumulators_[a].key < accumulators_[b].key; });
  stats->cells_with_enough_points = candidates_.size();
  const std::size_t keep = (max_cells == 0 || candidates_.size() <= max_cells) ? candidates_.size() : max_cells;
  cells_.clear();
  for (std::size_t i = 0; i < keep; ++i) {
    ScanCell c;
    if (to_gaussian(accumulators_[candidates_[i * candidates_.size() / keep]], &c)) cells_.push_back(c);
  }
  stats->cells_used = cells_.size();
  return cells_;
}

const std::vector<Eigen::Vector3d>& ScanNdtBuilder::merged_means(int factor, std::uint32_t min_points) {
  const auto floor_div = [factor](std::int32_t v) { return v >= 0 ? v / factor : -((-v + factor - 1) / factor); };
  merged_.clear();
  merged_index_.reset(accumulators_.size());
  for (const Accumulator& a : accumulators_) {
    const CellKey parent{floor_div(a.cell.x), floor_div(a.cell.y), floor_div(a.cell.z)};
    bool inserted = false;
    std::uint32_t* slot = merged_index_.find_or_insert(pack_key(parent), &inserted);
    if (inserted) {
      *slot = static_cast<std::uint32_t>(merged_.size());
      merged_.emplace_back();
    }
    MeanAccumulator& m = merged_[*slot];
    m.sum += Eigen::Vector3d(a.sum[0], a.sum[1], a.sum[2]) + a.n * cell_center(a.cell, voxel_size_);
    m.n += a.n;
  }
  means_.clear();
  for (const MeanAccumulator& m : merged_) {
    if (m.n >= min_points) means_.push_back(m.sum / m.n);
  }
  return means_;
}

}  // namespace steadymap
