#include "steadymap/partition/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steadymap {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kPi = 3.141592653589793;
constexpr double kMinDistance = 0.01;  ///< d0 of Zhang et al.: a point on an edge counts as 1 cm from it [m].

struct Extent {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

/// Distances of the projections c to the nearer of the two edges lo and hi: the edge whose
/// distance vector is shorter (Zhang et al., Algorithm 4, D1 and D2).
void edge_distances(const std::vector<double>& c, const Extent& e, std::vector<double>* d) {
  double to_lo = 0.0, to_hi = 0.0;
  for (double v : c) {
    to_lo += (v - e.lo) * (v - e.lo);
    to_hi += (e.hi - v) * (e.hi - v);
  }
  d->resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) (*d)[i] = to_lo <= to_hi ? c[i] - e.lo : e.hi - c[i];
}

}  // namespace

Footprint fit_footprint(const std::vector<Eigen::Vector2f>& points_xy, double angle_step) {
  Footprint f;
  if (points_xy.empty()) return f;
  if (points_xy.size() < 2) {
    f.centre = points_xy.front().cast<double>();
    return f;
  }
  const std::size_t n = points_xy.size();
  std::vector<double> c1(n), c2(n), d1, d2;
  double best = -1.0, best_theta = 0.0;
  const int steps = std::max(1, static_cast<int>(std::ceil(kHalfPi / angle_step)));
  for (int s = 0; s < steps; ++s) {
    const double theta = s * kHalfPi / steps, ct = std::cos(theta), st = std::sin(theta);
    Extent e1, e2;
    for (std::size_t i = 0; i < n; ++i) {
      c1[i] = ct * points_xy[i].x() + st * points_xy[i].y();
      c2[i] = -st * points_xy[i].x() + ct * points_xy[i].y();
      e1.add(c1[i]);
      e2.add(c2[i]);
    }
    edge_distances(c1, e1, &d1);
    edge_distances(c2, e2, &d2);
    double closeness = 0.0;
    for (std::size_t i = 0; i < n; ++i) closeness += 1.0 / std::max(std::min(d1[i], d2[i]), kMinDistance);
    if (closeness > best) best = closeness, best_theta = theta;
  }
  const double ct = std::cos(best_theta), st = std::sin(best_theta);
  Extent e1, e2;
  for (const Eigen::Vector2f& p : points_xy) {
    e1.add(ct * p.x() + st * p.y());
    e2.add(-st * p.x() + ct * p.y());
  }
  const double m1 = 0.5 * (e1.lo + e1.hi), m2 = 0.5 * (e2.lo + e2.hi);
  f.centre = Eigen::Vector2d(ct * m1 - st * m2, st * m1 + ct * m2);
  const double l1 = e1.hi - e1.lo, l2 = e2.hi - e2.lo;
  f.length = std::max(l1, l2);
  f.width = std::min(l1, l2);
  f.heading = l1 >= l2 ? best_theta : best_theta + kHalfPi;
  if (f.heading >= kPi) f.heading -= kPi;
  return f;
}

}  // namespace steadymap
