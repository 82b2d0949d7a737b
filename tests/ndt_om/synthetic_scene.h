#pragma once
// A tiny ray-cast world of axis-aligned boxes for mapper tests: each box has a dynamic class, a
// lidar at a given origin casts a regular fan of rays, and the nearest box hit gives the point.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/ndt_om/ndt_om_builder.h"

namespace steadymap::test {

/// The builder's defaults on one traversal thread (what the mapper tests start from).
inline NdtOmConfig base_config() {
  NdtOmConfig c;
  c.num_threads = 1;
  return c;
}

struct Box {
  Eigen::Vector3d lo, hi;  ///< [m, world]
  DynamicClass cls = DynamicClass::kStatic;
};

/// Distance along the unit ray o + t·u to the first intersection with b, or +inf.
inline double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Box& b) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(u[i]) < 1e-12) {
      if (o[i] < b.lo[i] || o[i] > b.hi[i]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (b.lo[i] - o[i]) / u[i], c = (b.hi[i] - o[i]) / u[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

/// A scan of the boxes from `origin`: azimuths in [az0, az1] and elevations in [el0, el1] (rad,
/// z up), n_az × n_el rays, max range 100 m. Rays that hit nothing give no point.
inline MapScan cast_scan(const std::vector<Box>& boxes, const Eigen::Vector3d& origin, double az0, double az1, int n_az,
                         double el0, double el1, int n_el) {
  MapScan scan;
  scan.origin_world = origin;
  for (int i = 0; i < n_az; ++i) {
    const double az = az0 + (az1 - az0) * (n_az == 1 ? 0.5 : i / double(n_az - 1));
    for (int j = 0; j < n_el; ++j) {
      const double el = el0 + (el1 - el0) * (n_el == 1 ? 0.5 : j / double(n_el - 1));
      const Eigen::Vector3d u(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      double best = 100.0;
      int hit = -1;
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        const double t = ray_box(origin, u, boxes[b]);
        if (t < best) best = t, hit = static_cast<int>(b);
      }
      if (hit < 0) continue;
      scan.points_world.push_back(origin + best * u);
      scan.classes.push_back(boxes[hit].cls);
    }
  }
  return scan;
}

}  // namespace steadymap::test
