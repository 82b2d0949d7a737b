#include "steadymap/partition/cluster_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "steadymap/formats/flat_table.h"

namespace steadymap {
namespace {

/// Points bucketed in square cells of `cell` metres for nearest-neighbour queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector2f>& points, double cell) : points_(points), inv_(1.0 / cell) {
    std::vector<std::uint32_t> cell_of(points.size());
    bool inserted = false;
    for (std::size_t i = 0; i < points.size(); ++i) cell_of[i] = index_.find_or_insert(key(points[i].cast<double>()), &inserted);
    start_.assign(index_.size() + 1, 0);
    for (std::uint32_t c : cell_of) ++start_[c + 1];
    for (std::size_t c = 0; c < index_.size(); ++c) start_[c + 1] += start_[c];
    order_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) order_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  /// Index of the nearest point within `radius` (≤ the cell size) of q, or −1.
  int nearest(const Eigen::Vector2d& q, double radius) const {
    const CellKey k = unpack_key(key(q));
    double best = radius * radius;
    int found = -1;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::uint32_t c = index_.find(pack_key({k.x + dx, k.y + dy, 0}));
        if (c == FlatIndex::kNotFound) continue;
        for (std::uint32_t j = start_[c]; j < start_[c + 1]; ++j) {
          const Eigen::Vector2d p = points_[order_[j]].cast<double>();
          const double d2 = (p - q).squaredNorm();
          if (d2 <= best) {
            best = d2;
            found = static_cast<int>(order_[j]);
          }
        }
      }
    }
    return found;
  }

  std::uint64_t key(const Eigen::Vector2d& p) const {
    return pack_key({static_cast<std::int32_t>(std::floor(p.x() * inv_)), static_cast<std::int32_t>(std::floor(p.y() * inv_)), 0});
  }
  /// Calls f(index) for the points within `radius` (≤ the cell size) of q.
  template <class F>
  void within(const Eigen::Vector2d& q, double radius, F&& f) const {
    const CellKey k = unpack_key(key(q));
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::uint32_t c = index_.find(pack_key({k.x + dx, k.y + dy, 0}));
        if (c == FlatIndex::kNotFound) continue;
        for (std::uint32_t j = start_[c]; j < start_[c + 1]; ++j) {
          if ((points_[order_[j]].cast<double>() - q).squaredNorm() <= radius * radius) f(order_[j]);
        }
      }
    }
  }

 private:
  const std::vector<Eigen::Vector2f>& points_;
  double inv_;
  FlatIndex index_;
  std::vector<std::uint32_t> start_, order_;
};

/// Information of each target point: I (point to point) + line_weight · n nᵀ, n = the normal of
/// the local line through its neighbours (point to line).
std::vector<Eigen::Matrix2d> point_information(const std::vector<Eigen::Vector2f>& points, const PointGrid& grid,
                                               double radius, double line_weight) {
  std::vector<Eigen::Matrix2d> info(points.size(), Eigen::Matrix2d::Identity());
  if (line_weight <= 0.0) return info;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum_sq = Eigen::Matrix2d::Zero();
    int n = 0;
    grid.within(points[i].cast<double>(), radius, [&](std::uint32_t j) {
      const Eigen::Vector2d q = points[j].cast<double>();
      sum += q;
      sum_sq += q * q.transpose();
      ++n;
    });
    if (n < 3) continue;
    const Eigen::Matrix2d cov = sum_sq / n - (sum / n) * (sum / n).transpose();
    // Smallest-eigenvalue eigenvector of a symmetric 2×2 matrix, in closed form.
    const double a = cov(0, 0), b = cov(0, 1), d = cov(1, 1);
    const double lambda_min = 0.5 * (a + d) - std::sqrt(0.25 * (a - d) * (a - d) + b * b);
    Eigen::Vector2d normal = std::abs(b) > 1e-12 ? Eigen::Vector2d(b, lambda_min - a) : (a < d ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
    normal.normalize();
    info[i] += line_weight * normal * normal.transpose();
  }
  return info;
}

}  // namespace

Registration register_translation(const std::vector<Eigen::Vector2f>& before, const std::vector<Eigen::Vector2f>& after,
                                  const Eigen::Vector2d& initial, double radius_start, double radius_end, int iterations,
                                  double line_weight) {
  Registration r;
  r.shift = initial;
  if (before.empty() || after.empty()) return r;
  const PointGrid grid(after, radius_start);
  const std::vector<Eigen::Matrix2d> info = point_information(after, grid, std::min(0.3, radius_start), line_weight);
  for (int it = 0; it < iterations; ++it) {
    const int shrink = std::max(1, iterations / 2 - 1);
    const double radius = it >= shrink ? radius_end : radius_start + (radius_end - radius_start) * it / shrink;
    // Normal equations: Σ H (q − (p + d + step)) = 0.
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    std::size_t matched = 0;
    for (const Eigen::Vector2f& p : before) {
      const Eigen::Vector2d moved = p.cast<double>() + r.shift;
      const int q = grid.nearest(moved, radius);
      if (q < 0) continue;
      A += info[q];
      b += info[q] * (after[q].cast<double>() - moved);
      ++matched;
    }
    r.inlier_fraction = static_cast<double>(matched) / before.size();
    if (matched == 0) break;
    const Eigen::Vector2d step = A.ldlt().solve(b);
    if (!step.allFinite()) break;
    r.shift += step;
    if (step.squaredNorm() < 1e-6 && radius == radius_end) break;
  }
  return r;
}

}  // namespace steadymap
