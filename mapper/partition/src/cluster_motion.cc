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
/// lookups, not hash probes. Sets of a few dozen points (most clusters) have no cells: a query
/// scans them all, faster than any search.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector2f>& points, double cell) {
    if (points.size() <= kLinearScan) {  // no cells: every query scans the points in index order
      order_.resize(points.size());
      sorted_.resize(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) order_[i] = static_cast<std::uint32_t>(i), sorted_[i] = points[i].cast<double>();
      slot_ = order_;
      return;
    }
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
    slot_.resize(points.size());
    for (std::uint32_t at = 0; at < order_.size(); ++at) slot_[order_[at]] = at;
  }
  /// Index of the nearest point within `radius` of q, or −1 (ties: the hint, else the first one found). q's own
  /// cell is searched first, then the cells around it within the radius, each skipped (a whole
  /// column at once) when its box is farther than the best point so far: a dense cluster costs a
  /// few points per query, not all points within the radius.
  /// hint: a point to start from (−1: none); when within the radius its distance bounds the search
  /// from the start, so that fewer cells are visited (the previous iteration's match, usually the
  /// nearest again).
  int nearest(const Eigen::Vector2d& q, double radius, int hint = -1) const {
    double best = radius * radius;
    int found = -1;
    if (hint >= 0) {
      const double d2 = (hinted(hint) - q).squaredNorm();
      if (d2 <= best) best = d2, found = hint;
    }
    if (start_.empty()) return nearest_of(q, best, 0, static_cast<std::uint32_t>(sorted_.size()), found);
    const double ux = q.x() * inv_, uy = q.y() * inv_, fx = std::floor(ux), fy = std::floor(uy);
    int reach = std::max(1, static_cast<int>(std::ceil(radius * inv_)));  // cells the radius spans
    // Queries beyond the grid's reach (beyond int64 too) find nothing.
    if (!(fx - x0_ >= -reach && fx - x0_ < nx_ + reach && fy - y0_ >= -reach && fy - y0_ < ny_ + reach)) return -1;
    const std::int64_t kx = static_cast<std::int64_t>(fx) - x0_, ky = static_cast<std::int64_t>(fy) - y0_;
    const double rx = ux - fx, ry = uy - fy, cell2 = 1.0 / (inv_ * inv_);  // q within its cell [0, 1)², cell² [m²]
    // Cells d > 1 columns away are at least d − 1 cells from q: beyond the best so far (the hint's
    // distance) when d − 1 > √best / cell. They are skipped below anyway; not looping over them is
    // cheaper (one ring more than needed, against rounding).
    if (found >= 0) reach = std::min(reach, 2 + static_cast<int>(std::sqrt(best) * inv_));
    // Squared distance [m²] from q to the cells `d` columns (rows) away along one axis.
    const auto gap2 = [cell2](int d, double r) {
      const double g = d > 0 ? d - r : d < 0 ? r - (d + 1) : 0.0;
      return g * g * cell2;
    };
    const auto scan = [&](std::int64_t cx, std::int64_t cy) {
      const std::size_t c = static_cast<std::size_t>(index_of(cx, cy));
      found = nearest_of(q, best, start_[c], start_[c + 1], found, &best);
    };
    if (kx >= 0 && kx < nx_ && ky >= 0 && ky < ny_) scan(kx, ky);
    for (int dx = -reach; dx <= reach; ++dx) {
      const std::int64_t cx = kx + dx;
      const double gx2 = gap2(dx, rx);
      if (cx < 0 || cx >= nx_ || gx2 > best) continue;
      for (int dy = -reach; dy <= reach; ++dy) {
        const std::int64_t cy = ky + dy;
        if ((dx == 0 && dy == 0) || cy < 0 || cy >= ny_ || gx2 + gap2(dy, ry) > best) continue;
        scan(cx, cy);
      }
    }
    return found;
  }
  /// The point of original index i.
  const Eigen::Vector2d& hinted(int i) const { return sorted_[slot_[static_cast<std::size_t>(i)]]; }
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
    if (start_.empty()) {
      for (std::uint32_t j = 0; j < sorted_.size(); ++j) f(j);
      return;
    }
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

  /// Small sets are scanned whole: below this many points that is faster than any cell search.
  static constexpr std::size_t kLinearScan = 48;
  /// The nearest of slots [from, to) closer than `best` (or at it while none is found), or `found`;
  /// *best_out gets the new best.
  int nearest_of(const Eigen::Vector2d& q, double best, std::uint32_t from, std::uint32_t to, int found,
                 double* best_out = nullptr) const {
    for (std::uint32_t j = from; j < to; ++j) {
      const double d2 = (sorted_[j] - q).squaredNorm();
      if (d2 < best || (found < 0 && d2 <= best)) {
        best = d2;
        found = static_cast<int>(order_[j]);
      }
    }
    if (best_out) *best_out = best;
    return found;
  }

  double inv_ = 1.0;
  std::int64_t x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, order_, slot_;  ///< slot_: inverse of order_.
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
  // One grid for every radius, with cells of the last (smallest) radius; each point's search
  // starts from its match of the previous iteration. The nearest point within the radius does not
  // depend on the grid (only the order in which exact ties are met would), so this gives the
  // matches of a grid per radius without rebuilding it and with fewer points compared (callgrind:
  // a tenth fewer instructions in the registration).
  constexpr double kMinCell = 1e-3;  // m
  const double info_radius = std::min(0.3, radius_start);
  const bool point_to_line = line_weight > 0.0;
  const std::vector<Eigen::Matrix2d> info =
      point_to_line ? point_information(after, info_radius, std::max(info_radius, kMinCell), line_weight) : std::vector<Eigen::Matrix2d>();
  const PointGrid grid(after, std::max(std::min(radius_start, radius_end), kMinCell));
  std::vector<int> match(before.size(), -1);
  for (int it = 0; it < iterations; ++it) {
    const int shrink = std::max(1, iterations / 2 - 1);
    const double radius = it >= shrink ? radius_end : radius_start + (radius_end - radius_start) * it / shrink;
    // Normal equations: Σ H (q − (p + d + step)) = 0; H = I without the point-to-line term.
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    std::size_t matched = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const Eigen::Vector2d moved = before[i].cast<double>() + r.shift;
      const int q = grid.nearest(moved, radius, match[i]);
      match[i] = q;
      if (q < 0) continue;
      if (point_to_line) {
        A += info[q];
        b += info[q] * (after[q].cast<double>() - moved);
      } else {
        b += after[q].cast<double>() - moved;
      }
      ++matched;
    }
    if (!point_to_line) A.diagonal().setConstant(static_cast<double>(matched));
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
