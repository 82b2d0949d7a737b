#include "steadymap/simulator/ground.h"

#include <algorithm>
#include <cmath>

#include "steadymap/simulator/semantic.h"

namespace steadymap::sim {

std::uint16_t semantic_of(GroundClass c) {
  switch (c) {
    case GroundClass::kRoad: return kitti::kRoad;
    case GroundClass::kSidewalk: return kitti::kSidewalk;
    case GroundClass::kParking: return kitti::kParking;
    case GroundClass::kLaneMarking: return kitti::kLaneMarking;
    case GroundClass::kTerrain: break;
  }
  return kitti::kTerrain;
}

double ElevationModel::max_slope_on(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double cos_h,
                                    double sin_h) const {
  const double tilt = std::sqrt(tilt_x * tilt_x + tilt_y * tilt_y);
  const Eigen::Vector2d dir(cos_h, sin_h);
  const double ua = (a - ramp_origin).dot(dir) / ramp_length, ub = (b - ramp_origin).dot(dir) / ramp_length;
  const bool on_ramp = std::max(ua, ub) > 0.0 && std::min(ua, ub) < 1.0;
  return tilt + (on_ramp ? 1.5 * std::abs(ramp_rise) / ramp_length : 0.0) + 1e-9;
}

Ground::Ground(const ElevationModel& elevation, const Eigen::Vector2d& raster_min, double cell, int cols, int rows,
               double kerb_height)
    : elevation_(elevation),
      min_(raster_min),
      cell_(cell),
      cols_(cols),
      rows_(rows),
      kerb_height_(kerb_height),
      cos_h_(std::cos(elevation.ramp_heading)),
      sin_h_(std::sin(elevation.ramp_heading)),
      classes_(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), GroundClass::kTerrain) {}

void Ground::paint_rectangle(const Eigen::Vector2d& centre, double yaw, double length, double width, GroundClass c) {
  const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-std::sin(yaw), std::cos(yaw));
  const double r = 0.5 * std::hypot(length, width);
  const int i0 = std::max(0, static_cast<int>(std::floor((centre.x() - r - min_.x()) / cell_)));
  const int i1 = std::min(cols_ - 1, static_cast<int>(std::floor((centre.x() + r - min_.x()) / cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((centre.y() - r - min_.y()) / cell_)));
  const int j1 = std::min(rows_ - 1, static_cast<int>(std::floor((centre.y() + r - min_.y()) / cell_)));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d p = min_ + cell_ * Eigen::Vector2d(i + 0.5, j + 0.5) - centre;
      if (std::abs(p.dot(ax)) <= 0.5 * length && std::abs(p.dot(ay)) <= 0.5 * width) {
        classes_[static_cast<std::size_t>(j) * cols_ + i] = c;
      }
    }
  }
}

Ground Ground::resampled(const Eigen::Vector2d& raster_min, int cols, int rows,
                         const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& to_this) const {
  Ground out(elevation_, raster_min, cell_, cols, rows, kerb_height_);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const Eigen::Vector2d p = to_this(raster_min + cell_ * Eigen::Vector2d(i + 0.5, j + 0.5));
      out.classes_[static_cast<std::size_t>(j) * cols + i] = at(p.x(), p.y());
    }
  }
  out.finish_painting();
  return out;
}

void Ground::finish_painting() {
  coarse_cols_ = cols_ / kCoarse + 1;
  coarse_rows_ = rows_ / kCoarse + 1;
  coarse_sidewalk_.assign(static_cast<std::size_t>(coarse_cols_) * coarse_rows_, 0);
  for (int j = 0; j < rows_; ++j) {
    for (int i = 0; i < cols_; ++i) {
      if (classes_[static_cast<std::size_t>(j) * cols_ + i] != GroundClass::kSidewalk) continue;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ci = i / kCoarse + di, cj = j / kCoarse + dj;
          if (ci >= 0 && cj >= 0 && ci < coarse_cols_ && cj < coarse_rows_) coarse_sidewalk_[static_cast<std::size_t>(cj) * coarse_cols_ + ci] = 1;
        }
    }
  }
}

bool Ground::near_sidewalk(double x, double y) const {
  const double fx = (x - min_.x()) / (cell_ * kCoarse), fy = (y - min_.y()) / (cell_ * kCoarse);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < coarse_cols_ && fy < coarse_rows_)) return false;
  return coarse_sidewalk_[static_cast<std::size_t>(fy) * coarse_cols_ + static_cast<std::size_t>(fx)] != 0;
}

GroundClass Ground::at(double x, double y) const {
  const double fx = (x - min_.x()) / cell_, fy = (y - min_.y()) / cell_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_)) return GroundClass::kTerrain;
  return classes_[static_cast<std::size_t>(fy) * cols_ + static_cast<std::size_t>(fx)];
}

double Ground::solve(const Ray& ray, double t_max, double offset, double rate_max) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  // f(t) > 0 once the ray is below the surface raised by `offset` (z down).
  auto f = [&](double t) {
    return o.z() + t * d.z() + elevation_.elevation(o.x() + t * d.x(), o.y() + t * d.y(), cos_h_, sin_h_) + offset;
  };
  auto slope = [&](double t) {
    const Eigen::Vector2d g = elevation_.gradient(o.x() + t * d.x(), o.y() + t * d.y(), cos_h_, sin_h_);
    return d.z() + g.x() * d.x() + g.y() * d.y();
  };
  const double f0 = f(0.0);
  if (f0 >= 0.0) return -1.0;  // origin under the surface
  // Newton from the origin: the ground is nearly planar, so this converges in two or three steps.
  double t = 0.0, fv = f0;
  for (int k = 0; k < 6 && std::abs(fv) > 1e-7; ++k) {
    const double fp = slope(t);
    if (fp <= 1e-9) break;
    t -= fv / fp;
    if (t < 0.0 || t > 2.0 * t_max) break;
    fv = f(t);
  }
  // Accept it if it is a root where the ray goes in and the ray was above the ground before it
  // (checked only for grazing rays: a ray that meets the ground at a clear angle cannot have
  // touched this gentle terrain before).
  if (std::abs(fv) <= 1e-6 && t > 0.0) {
    const double s_root = slope(t);
    if (s_root > 0.0 && (s_root > 0.08 || (f(0.25 * t) < 0.0 && f(0.5 * t) < 0.0 && f(0.75 * t) < 0.0))) {
      return t < t_max ? t : -1.0;
    }
  }
  // Fallback for grazing rays over the ramp: conservative steps (f rises by at most rate_max per
  // metre, so no step passes the first root), then Newton polish.
  t = 0.0;
  fv = f0;
  for (int i = 0; i < 200 && fv < -1e-4; ++i) {
    t += -fv / rate_max;
    if (t > t_max) return -1.0;
    fv = f(t);
  }
  if (fv < -1e-4) return -1.0;
  for (int k = 0; k < 3; ++k) {
    const double fp = slope(t);
    if (fp < 0.2 * rate_max) break;
    const double tn = t - fv / fp;
    if (tn <= 0.0) break;
    t = tn;
    fv = f(t);
  }
  return t < t_max ? t : -1.0;
}

double Ground::kerb_hit(const Ray& ray, double t_base, double rate_max, bool* face) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const double dh = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const Eigen::Vector3d p = o + t_base * d;
  // The ray is below the sidewalk top only in the last stretch before the base hit, `span` metres
  // long horizontally. A sidewalk band is 2.5 m wide, so a shorter stretch that crosses one has an
  // end on it; longer (grazing) stretches are checked with the coarse mask.
  const Eigen::Vector2d g = elevation_.gradient(p.x(), p.y(), cos_h_, sin_h_);
  const double drop = std::max(1e-3, d.z() + g.x() * d.x() + g.y() * d.y());  // metres down per metre of ray
  const double t_before = std::max(0.0, t_base - kerb_height_ / drop);
  const Eigen::Vector3d before = o + t_before * d;
  const bool kerbs = (t_base - t_before) * dh < 2.4
                         ? (at(p.x(), p.y()) == GroundClass::kSidewalk || at(before.x(), before.y()) == GroundClass::kSidewalk)
                         : (near_sidewalk(p.x(), p.y()) || near_sidewalk(before.x(), before.y()));
  const double t_top = kerbs ? solve(ray, t_base, kerb_height_, rate_max) : -1.0;
  if (t_top <= 0.0) return -1.0;
  const double step = dh > 1e-6 ? std::min(0.15 / dh, 0.5) : t_base;
  for (double ts = t_top; ts < t_base; ts += step) {  // first sidewalk cell below the kerb top
    const Eigen::Vector3d ps = o + ts * d;
    if (at(ps.x(), ps.y()) == GroundClass::kSidewalk) {
      *face = ts > t_top;
      return ts;
    }
  }
  return -1.0;
}

bool Ground::cast(const Ray& ray, double t_max, RayHit* hit) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const double dh = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const double slope = elevation_.max_slope_on(o.head<2>(), o.head<2>() + t_max * d.head<2>(), cos_h_, sin_h_);
  const double rate_max = d.z() + slope * dh;
  if (rate_max <= 1e-9) return false;  // never comes down to the ground
  const double t_base = solve(ray, t_max, 0.0, rate_max);
  if (t_base < 0.0) return false;
  bool kerb_face = false;
  const double t_kerb = kerb_hit(ray, t_base, rate_max, &kerb_face);
  const double t = t_kerb > 0.0 ? t_kerb : t_base;
  const Eigen::Vector3d p = o + t * d;
  const GroundClass cls = t_kerb > 0.0 ? GroundClass::kSidewalk : at(p.x(), p.y());
  const Eigen::Vector2d g = elevation_.gradient(p.x(), p.y(), cos_h_, sin_h_);
  hit->t = t;
  hit->normal = kerb_face ? Eigen::Vector3d(-d.x(), -d.y(), 0.0).normalized()
                          : Eigen::Vector3d(-g.x(), -g.y(), -1.0).normalized();
  hit->edge_distance = 1e9;
  hit->surface = Surface{};
  hit->surface.semantic = semantic_of(cls);
  hit->surface.reflectivity = kitti::reflectivity(hit->surface.semantic);
  return true;
}

}  // namespace steadymap::sim
