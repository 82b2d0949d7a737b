#include "steadymap/simulator/bend.h"

#include <cmath>
#include <stdexcept>

#include "steadymap/formats/core/pose.h"
#include "steadymap/simulator/rng.h"

namespace steadymap::sim {

StreetBend::StreetBend(const BendConfig& c, std::uint64_t seed) {
  if (c.waves < 0 || !(c.max_slope >= 0.0) || !(c.wavelength_min > 0.0) || !(c.wavelength_max >= c.wavelength_min)) {
    throw std::invalid_argument("bend: expected waves ≥ 0, max_slope ≥ 0 and 0 < wavelength_min ≤ wavelength_max");
  }
  if (c.waves * c.max_slope >= 0.7) {
    throw std::invalid_argument("bend: waves × max_slope must stay below 0.7 (streets would fold over)");
  }
  Rng rng(seed);
  for (std::vector<Wave>* axis : {&f_, &g_}) {
    for (int k = 0; k < c.waves; ++k) {
      Wave w;
      const double wavelength = rng.uniform(c.wavelength_min, c.wavelength_max);
      w.wavenumber = 2.0 * M_PI / wavelength;
      w.amplitude = rng.uniform(0.5, 1.0) * c.max_slope / w.wavenumber;
      w.phase = rng.uniform(0.0, 2.0 * M_PI);
      axis->push_back(w);
    }
  }
}

double StreetBend::slope(const std::vector<Wave>& w, double u) {
  double s = 0.0;
  for (const Wave& k : w) s += k.amplitude * k.wavenumber * std::cos(k.wavenumber * u + k.phase);
  return s;
}

Eigen::Vector2d StreetBend::to_grid(const Eigen::Vector2d& q) const { return to_grid(q, q); }

Eigen::Vector2d StreetBend::to_grid(const Eigen::Vector2d& q, const Eigen::Vector2d& start) const {
  // x = q.x − f(y), y = q.y − g(x): a contraction by |f'|·|g'| < 0.5 per sweep.
  Eigen::Vector2d p = start;
  for (int k = 0; k < 60; ++k) {
    const double y = q.y() - sum(g_, p.x());
    const double x = q.x() - sum(f_, y);
    const bool done = std::abs(x - p.x()) < 1e-10 && std::abs(y - p.y()) < 1e-10;
    p = {x, y};
    if (done) break;
  }
  return p;
}

Eigen::Matrix2d StreetBend::jacobian(const Eigen::Vector2d& p) const {
  Eigen::Matrix2d J;
  J << 1.0, slope(f_, p.y()), slope(g_, p.x()), 1.0;
  return J;
}

double StreetBend::yaw_local(const Eigen::Vector2d& p_grid, double yaw_grid) const {
  const Eigen::Vector2d d = jacobian(p_grid) * Eigen::Vector2d(std::cos(yaw_grid), std::sin(yaw_grid));
  return std::atan2(d.y(), d.x());
}

double StreetBend::max_shear() const {
  double s = 0.0;
  for (const std::vector<Wave>* axis : {&f_, &g_})
    for (const Wave& w : *axis) s += w.amplitude * w.wavenumber;
  return s;
}

namespace {


Primitive moved_rigidly(const Primitive& p, const StreetBend& bend) {
  Primitive q = p;
  const Eigen::Vector2d c_grid(p.cx, p.cy);
  const Eigen::Vector2d c_local = bend.to_local(c_grid);
  q.cx = c_local.x();
  q.cy = c_local.y();
  q.window_shift = static_cast<float>(p.window_shift + (p.cx + p.cy) - (q.cx + q.cy));  // the same window grid
  if (p.shape == Shape::kBox || p.shape == Shape::kProfile) {
    const double yaw = bend.yaw_local(c_grid, std::atan2(p.sin_yaw, p.cos_yaw));
    q.cos_yaw = std::cos(yaw);
    q.sin_yaw = std::sin(yaw);
  }
  return q;
}

}  // namespace

void bend_primitive(const Primitive& p, const StreetBend& bend, std::vector<Primitive>* out) {
  // Only a box long along its own x axis is cut: every frontage box has x along its street, so a
  // box long across it (a deep house, a party wall) stays whole and square to the street.
  if (p.shape != Shape::kBox || 2.0 * p.half_x <= kMaxRigidLength) {
    out->push_back(moved_rigidly(p, bend));
    return;
  }
  const Eigen::Vector2d c_grid(p.cx, p.cy);
  const Eigen::Vector2d axis_grid(p.cos_yaw, p.sin_yaw);
  const int n = static_cast<int>(std::ceil(2.0 * p.half_x / kMaxRigidLength));
  const double piece = 2.0 * p.half_x / n;
  std::vector<Eigen::Vector2d> ends_local(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) ends_local[k] = bend.to_local(c_grid + (-p.half_x + k * piece) * axis_grid);
  std::vector<double> yaw(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d d = ends_local[k + 1] - ends_local[k];
    yaw[k] = std::atan2(d.y(), d.x());
  }
  for (int k = 0; k < n; ++k) {
    // At a joint turning by Δ the pieces' side faces, half_y off the line, part by half_y·Δ.
    const double grow_start = k > 0 ? 0.5 * p.half_y * std::abs(wrap_angle(yaw[k] - yaw[k - 1])) : 0.0;
    const double grow_end = k + 1 < n ? 0.5 * p.half_y * std::abs(wrap_angle(yaw[k + 1] - yaw[k])) : 0.0;
    const Eigen::Vector2d dir(std::cos(yaw[k]), std::sin(yaw[k]));
    const double length = (ends_local[k + 1] - ends_local[k]).norm();
    const double shift_along = 0.5 * (grow_end - grow_start);
    const Eigen::Vector2d centre = 0.5 * (ends_local[k] + ends_local[k + 1]) + shift_along * dir;
    Primitive q = p;
    q.cx = centre.x();
    q.cy = centre.y();
    q.cos_yaw = dir.x();
    q.sin_yaw = dir.y();
    q.half_x = 0.5 * length + 0.5 * (grow_start + grow_end);
    if (k > 0) q.surface.flags |= kJointLowX;
    if (k + 1 < n) q.surface.flags |= kJointHighX;
    // u along this piece + its cx + cy + shift = u along the whole wall + the wall's cx + cy + shift.
    const double offset = -p.half_x + (k + 0.5) * piece + shift_along;
    q.window_shift = static_cast<float>(p.window_shift + offset + (p.cx + p.cy) - (q.cx + q.cy));
    out->push_back(q);
  }
}

}  // namespace steadymap::sim
