#include "steadymap/simulator/scene_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steadymap::sim {
namespace {

// Footprint bounding box of a primitive (frame L).
void footprint_box(const Primitive& p, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  double ex = p.half_x, ey = p.half_x;
  if (p.shape == Shape::kBox || p.shape == Shape::kProfile) {
    ex = std::abs(p.cos_yaw) * p.half_x + std::abs(p.sin_yaw) * p.half_y;
    ey = std::abs(p.sin_yaw) * p.half_x + std::abs(p.cos_yaw) * p.half_y;
  }
  *lo = Eigen::Vector2d(p.cx - ex, p.cy - ey);
  *hi = Eigen::Vector2d(p.cx + ex, p.cy + ey);
}

}  // namespace

SceneGrid::SceneGrid(std::vector<Primitive> primitives, double cell_size)
    : primitives_(std::move(primitives)), cell_(cell_size) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const Primitive& p : primitives_) {
    Eigen::Vector2d a, b;
    footprint_box(p, &a, &b);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  if (primitives_.empty()) lo = hi = Eigen::Vector2d::Zero();
  min_ = lo - Eigen::Vector2d::Constant(cell_);
  cols_ = static_cast<int>(std::ceil((hi.x() - min_.x()) / cell_)) + 1;
  rows_ = static_cast<int>(std::ceil((hi.y() - min_.y()) / cell_)) + 1;
  const std::size_t n_cells = static_cast<std::size_t>(cols_) * rows_;
  std::vector<std::uint32_t> count(n_cells + 1, 0);
  auto for_cells = [&](const Primitive& p, auto&& fn) {
    Eigen::Vector2d a, b;
    footprint_box(p, &a, &b);
    const int i0 = static_cast<int>((a.x() - min_.x()) / cell_), i1 = static_cast<int>((b.x() - min_.x()) / cell_);
    const int j0 = static_cast<int>((a.y() - min_.y()) / cell_), j1 = static_cast<int>((b.y() - min_.y()) / cell_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) fn(static_cast<std::size_t>(j) * cols_ + i);
  };
  for (const Primitive& p : primitives_) for_cells(p, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < n_cells; ++c) count[c + 1] += count[c];
  cell_start_ = count;
  ids_.resize(count[n_cells]);
  cell_top_.assign(n_cells, std::numeric_limits<float>::max());
  top_ = std::numeric_limits<double>::max();
  for (std::uint32_t id = 0; id < primitives_.size(); ++id) {
    const float top = static_cast<float>(primitives_[id].z_top) - 0.01f;
    top_ = std::min(top_, static_cast<double>(top));
    for_cells(primitives_[id], [&](std::size_t c) {
      ids_[count[c]++] = id;
      cell_top_[c] = std::min(cell_top_[c], top);
    });
  }
}

bool SceneGrid::cast(const Ray& ray, double t_max, std::uint64_t ray_key, CastScratch& scratch, RayHit* hit) const {
  if (primitives_.empty()) return false;
  if (scratch.stamp.size() != primitives_.size() || scratch.counter == std::numeric_limits<std::uint32_t>::max()) {
    scratch.stamp.assign(primitives_.size(), 0);
    scratch.counter = 0;
  }
  const std::uint32_t stamp = ++scratch.counter;
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  double fx = (o.x() - min_.x()) / cell_, fy = (o.y() - min_.y()) / cell_;
  if (fx < 0 || fy < 0 || fx >= cols_ || fy >= rows_) return false;  // the town has margins: the sensor is inside
  int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const int step_i = d.x() > 0 ? 1 : -1, step_j = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_x = std::abs(d.x()) > 1e-12 ? cell_ / std::abs(d.x()) : inf;
  const double dt_y = std::abs(d.y()) > 1e-12 ? cell_ / std::abs(d.y()) : inf;
  double t_x = std::abs(d.x()) > 1e-12 ? ((d.x() > 0 ? (i + 1 - fx) : (fx - i)) * cell_) / std::abs(d.x()) : inf;
  double t_y = std::abs(d.y()) > 1e-12 ? ((d.y() > 0 ? (j + 1 - fy) : (fy - j)) * cell_) / std::abs(d.y()) : inf;
  double best = t_max;
  bool found = false;
  RayHit candidate;
  double t_cell = 0.0;
  const bool rising = d.z() < 0.0;
  while (t_cell <= best) {
    const std::size_t c = static_cast<std::size_t>(j) * cols_ + i;
    // A rising ray is lowest where it enters a cell: above the cell's top, nothing there is hit.
    const double z_enter = o.z() + t_cell * d.z();
    if (rising && z_enter < top_) break;
    const std::uint32_t first = (rising && z_enter < cell_top_[c]) ? cell_start_[c + 1] : cell_start_[c];
    for (std::uint32_t k = first; k < cell_start_[c + 1]; ++k) {
      const std::uint32_t id = ids_[k];
      if (scratch.stamp[id] == stamp) continue;
      scratch.stamp[id] = stamp;
      if (intersect(primitives_[id], ray, best, ray_key, &candidate) && candidate.t < best) {
        best = candidate.t;
        *hit = candidate;
        found = true;
      }
    }
    if (t_x < t_y) {
      t_cell = t_x;
      t_x += dt_x;
      i += step_i;
      if (i < 0 || i >= cols_) break;
    } else {
      t_cell = t_y;
      t_y += dt_y;
      j += step_j;
      if (j < 0 || j >= rows_) break;
    }
  }
  return found;
}

}  // namespace steadymap::sim
