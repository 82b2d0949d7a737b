#include "steadymap/partition/cluster_motion.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Cholesky>


namespace steadymap {
namespace {

/// Points bucketed in square cells of `cell` metres for neighbour queries: a dense grid over the
/// points' bounding box (one ring of empty cells around it), each cell's points contiguous, in
/// index order. A cluster spans a few metres, so the grid is small; a query is a few array
/// lookups, not hash probes.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector2f>& points, double cell) {
    Eigen::Vector2d lo = points.front().cast<double>(), hi = lo;
    for (const Eigen::Vector2f& p : points) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
    // A pathologically small cell for the extent is widened (the searches stay exact: wider cells, fewer rings).
    constexpr double kMaxSide = 1024.0;
    inv_ = 1.0 / std::max(cell, (hi - lo).maxCoeff() / (kMaxSide - 3.0));
    x0_ = static_cast<std::int64_t>(std::floor(lo.x() * inv_)) - 1;
    y0_ = static_cast<std::int64_t>(std::floor(lo.y() * inv_)) - 1;
    nx_ = static_cast<std::int64_t>(std::floor(hi.x() * inv_)) - x0_ + 2;
    ny_ = static_cast<std::int64_t>(std::floor(hi.y() * inv_)) - y0_ + 2;
    std::vector<std::uint32_t> cell_of(points.size());
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell_of[i] = static_cast<std::uint32_t>(index_of(cell_x(points[i].x()), cell_y(points[i].y())));
      ++start_[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
    order_.resize(points.size());
    sorted_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::uint32_t at = fill[cell_of[i]]++;
      order_[at] = static_cast<std::uint32_t>(i);
      sorted_[at] = points[i].cast<double>();
    }
  }
  /// Index of the nearest point within `radius` of q, or −1 (ties: the first one found). Cells are
  /// searched in rings around q's, each skipped when its box is farther than the best point so far,
  /// so a dense cluster costs a few points per query, not all points within the radius.
  int nearest(const Eigen::Vector2d& q, double radius) const {
    const double ux = q.x() * inv_, uy = q.y() * inv_, fx = std::floor(ux), fy = std::floor(uy);
    const int rings = std::max(1, static_cast<int>(std::ceil(radius * inv_)));
    // Queries beyond the grid's reach (beyond int64 too) find nothing.
    if (!(fx - x0_ >= -rings && fx - x0_ < nx_ + rings && fy - y0_ >= -rings && fy - y0_ < ny_ + rings)) return -1;
    const std::int64_t kx = static_cast<std::int64_t>(fx) - x0_, ky = static_cast<std::int64_t>(fy) - y0_;
    const double rx = ux - fx, ry = uy - fy, cell2 = 1.0 / (inv_ * inv_);  // q within its cell [0, 1)², cell² [m²]
    // Distance [cells] from q to the cells `d` columns (rows) away along one axis.
    const auto gap = [](int d, double r) { return d > 0 ? d - r : d < 0 ? r - (d + 1) : 0.0; };
    double best = radius * radius;
    int found = -1;
    for (int ring = 0; ring <= rings; ++ring) {
      if (ring >= 2 && (ring - 1) * (ring - 1) * cell2 > best) break;  // every cell of the ring is farther
      for (int dx = -ring; dx <= ring; ++dx) {
        const std::int64_t cx = kx + dx;
        if (cx < 0 || cx >= nx_) continue;
        for (int dy = -ring; dy <= ring; ++dy) {
          if (std::max(std::abs(dx), std::abs(dy)) != ring) continue;
          const std::int64_t cy = ky + dy;
          if (cy < 0 || cy >= ny_) continue;
          const double gx = gap(dx, rx), gy = gap(dy, ry);
          if ((gx * gx + gy * gy) * cell2 > best) continue;
          const std::size_t c = static_cast<std::size_t>(index_of(cx, cy));
          for (std::uint32_t j = start_[c]; j < start_[c + 1]; ++j) {
            const double d2 = (sorted_[j] - q).squaredNorm();
            if (d2 < best || (found < 0 && d2 <= best)) {
              best = d2;
              found = static_cast<int>(order_[j]);
            }
          }
        }
      }
    }
    return found;
  }
  /// Calls f(index) for the points within `radius` (≤ the cell size) of q.
  template <class F>
  void within(const Eigen::Vector2d& q, double radius, F&& f) const {
    visit(q, [&](std::uint32_t j) {
      if ((sorted_[j] - q).squaredNorm() <= radius * radius) f(order_[j]);
    });
  }

 private:
  std::int64_t cell_x(double x) const { return static_cast<std::int64_t>(std::floor(x * inv_)) - x0_; }
  std::int64_t cell_y(double y) const { return static_cast<std::int64_t>(std::floor(y * inv_)) - y0_; }
  std::int64_t index_of(std::int64_t cx, std::int64_t cy) const { return cy * nx_ + cx; }
  /// Calls f(slot) for the points of the 3×3 cells around q (slots into sorted_ / order_).
  template <class F>
  void visit(const Eigen::Vector2d& q, F&& f) const {
    const double fx = std::floor(q.x() * inv_), fy = std::floor(q.y() * inv_);
    // Queries far outside the grid (beyond int64 too) find nothing.
    if (!(fx - x0_ >= -1.0 && fx - x0_ <= nx_ && fy - y0_ >= -1.0 && fy - y0_ <= ny_)) return;
    const std::int64_t kx = static_cast<std::int64_t>(fx) - x0_, ky = static_cast<std::int64_t>(fy) - y0_;
    for (std::int64_t cx = kx - 1; cx <= kx + 1; ++cx) {
      if (cx < 0 || cx >= nx_) continue;
      for (std::int64_t cy = ky - 1; cy <= ky + 1; ++cy) {
        if (cy < 0 || cy >= ny_) continue;
        const std::size_t c = static_cast<std::size_t>(index_of(cx, cy));
        for (std::uint32_t j = start_[c]; j < start_[c + 1]; ++j) f(j);
      }
    }
  }

  double inv_ = 1.0;
  std::int64_t x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, order_;
  std::vector<Eigen::Vector2d> sorted_;  ///< The points in slot order.
};

/// Information of each target point: I (point to point) + line_weight · n nᵀ, n = the normal of
/// the local line through its neighbours (point to line).
std::vector<Eigen::Matrix2d> point_information(const std::vector<Eigen::Vector2f>& points, double radius, double cell,
                                               double line_weight) {
  std::vector<Eigen::Matrix2d> info(points.size(), Eigen::Matrix2d::Identity());
  if (line_weight <= 0.0) return info;
  const PointGrid grid(points, cell);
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
  // The grid's cells are half the search radius (rebuilt when it shrinks: a cheap O(n) pass), so a
  // query visits few points.
  constexpr double kMinCell = 1e-3;  // m
  const double info_radius = std::min(0.3, radius_start);
  const std::vector<Eigen::Matrix2d> info =
      point_information(after, info_radius, std::max(info_radius, kMinCell), line_weight);
  std::optional<PointGrid> grid;
  double grid_radius = -1.0;
  for (int it = 0; it < iterations; ++it) {
    const int shrink = std::max(1, iterations / 2 - 1);
    const double radius = it >= shrink ? radius_end : radius_start + (radius_end - radius_start) * it / shrink;
    if (radius != grid_radius) grid.emplace(after, std::max(0.5 * radius, kMinCell)), grid_radius = radius;
    // Normal equations: Σ H (q − (p + d + step)) = 0.
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    std::size_t matched = 0;
    for (const Eigen::Vector2f& p : before) {
      const Eigen::Vector2d moved = p.cast<double>() + r.shift;
      const int q = grid->nearest(moved, radius);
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
