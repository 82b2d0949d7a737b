#pragma once
// Exact voxel traversal of a segment (Amanatides & Woo 1987): every voxel the segment passes
// through, in order, each once. Header-only: it is the inner loop of free-space carving.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include <Eigen/Core>

#include "steadymap/formats/core/cell_key.h"

namespace steadymap {

/// Calls visit(const CellKey&) for every voxel crossed by the segment from a_world to b_world
/// (both in the world frame, metres), starting with a's voxel and ending with b's voxel. Voxel v
/// spans [v·size, (v+1)·size) per axis, as cell_key_of. Returns the number of voxels visited,
/// which is exactly 1 + Σ|key(b) − key(a)| per axis: the walk never overshoots b's voxel, even
/// where rounding makes two boundary crossings tie (then the axis still short of b's voxel wins).
template <class Visit>
int traverse_voxels(const Eigen::Vector3d& a_world, const Eigen::Vector3d& b_world, double voxel_size, Visit&& visit) {
  // Scalars rather than arrays indexed by the axis: that keeps the walk in registers.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double inv = 1.0 / voxel_size;
  struct Axis {
    std::int32_t key, end, step;
    double t_max, t_delta;
  };
  const auto setup = [&](double a, double b) {
    Axis ax;
    ax.key = static_cast<std::int32_t>(std::floor(a));
    ax.end = static_cast<std::int32_t>(std::floor(b));
    ax.step = ax.end > ax.key ? 1 : (ax.end < ax.key ? -1 : 0);
    if (ax.step == 0) {
      ax.t_max = ax.t_delta = kInf;
    } else {
      const double d = b - a;
      const double boundary = ax.step > 0 ? ax.key + 1.0 : static_cast<double>(ax.key);
      ax.t_max = (boundary - a) / d;
      ax.t_delta = std::abs(1.0 / d);
    }
    return ax;
  };
  Axis x = setup(a_world.x() * inv, b_world.x() * inv);
  Axis y = setup(a_world.y() * inv, b_world.y() * inv);
  Axis z = setup(a_world.z() * inv, b_world.z() * inv);
  int remaining = std::abs(x.end - x.key) + std::abs(y.end - y.key) + std::abs(z.end - z.key);
  const int visited = remaining + 1;
  for (;;) {
    visit(CellKey{x.key, y.key, z.key});
    if (remaining == 0) break;
    // The axis whose boundary comes first, among those not yet at b's voxel (ties: x, then y).
    const double tx = x.key != x.end ? x.t_max : kInf;
    const double ty = y.key != y.end ? y.t_max : kInf;
    const double tz = z.key != z.end ? z.t_max : kInf;
    if (tx <= ty && tx <= tz) {
      x.key += x.step;
      x.t_max += x.t_delta;
    } else if (ty <= tz) {
      y.key += y.step;
      y.t_max += y.t_delta;
    } else {
      z.key += z.step;
      z.t_max += z.t_delta;
    }
    --remaining;
  }
  return visited;
}

}  // namespace steadymap
