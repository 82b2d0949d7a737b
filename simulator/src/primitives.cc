#include "steadymap/simulator/primitives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "steadymap/simulator/rng.h"

namespace steadymap::sim {
namespace {

constexpr double kEps = 1e-6;

// Window grid of a facade: u along the wall, v height above the ground (m). Each building has its
// own: window bays 2.4–4.2 m apart, windows filling 35–70 % of a bay, 1.1–1.7 m tall, storeys
// 2.8–3.4 m, the grid shifted along the wall (drawn from the object id, so it is the same for every
// ray and every day).
bool is_window(double u, double v, std::uint32_t object) {
  if (v < 1.0) return false;
  const double bay = 2.4 + 1.8 * hash_uniform(object, 41), fill = 0.35 + 0.35 * hash_uniform(object, 42);
  const double storey = 2.8 + 0.6 * hash_uniform(object, 43), tall = 1.1 + 0.6 * hash_uniform(object, 44);
  const double sill = 0.8 + 0.3 * hash_uniform(object, 45), shift = bay * hash_uniform(object, 46);
  const double fv = std::fmod(v, storey), fu = std::fmod(u + shift + 1000.0, bay);
  return fv > sill && fv < sill + tall && std::abs(fu - 0.5 * bay) < 0.5 * fill * bay;
}


bool intersect_box(const Primitive& p, const Ray& ray, double t_max, std::uint64_t key, RayHit* hit) {
  const double dx = ray.origin.x() - p.cx, dy = ray.origin.y() - p.cy;
  const double zc = 0.5 * (p.z_top + p.z_bottom), hz = 0.5 * (p.z_bottom - p.z_top);
  const double o[3] = {dx * p.cos_yaw + dy * p.sin_yaw, -dx * p.sin_yaw + dy * p.cos_yaw, ray.origin.z() - zc};
  const Eigen::Vector3d& d = ray.direction;
  const double v[3] = {d.x() * p.cos_yaw + d.y() * p.sin_yaw, -d.x() * p.sin_yaw + d.y() * p.cos_yaw, d.z()};
  const double h[3] = {p.half_x, p.half_y, hz};
  double t0 = kEps, t1 = t_max;
  int axis = -1;
  for (int i : {2, 0, 1}) {  // z first: most rays pass over or under
    if (std::abs(v[i]) < 1e-12) {
      if (std::abs(o[i]) > h[i]) return false;
      continue;
    }
    const double inv = 1.0 / v[i];
    double ta = (-h[i] - o[i]) * inv, tb = (h[i] - o[i]) * inv;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      axis = i;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  if (axis < 0) return false;  // origin inside, or entry before kEps
  double t = t0;
  const double local[3] = {o[0] + t * v[0], o[1] + t * v[1], o[2] + t * v[2]};
  double edge = 1e9, window_edge = 1e9;  // the latter leaves out ends that are joints of one wall
  for (int i = 0; i < 3; ++i) {
    if (i == axis) continue;
    edge = std::min(edge, h[i] - std::abs(local[i]));
    const bool joint = i == 0 && (p.surface.flags & (local[0] < 0.0 ? kJointLowX : kJointHighX));
    if (!joint) window_edge = std::min(window_edge, h[i] - std::abs(local[i]));
  }
  if ((p.surface.flags & kWindows) && axis < 2 && window_edge > 0.6) {
    const double u = axis == 0 ? local[1] : local[0];
    const double height = p.z_ground - (zc + local[2]);
    if (is_window(u + p.cx + p.cy + p.window_shift, height, p.surface.object)) {
      // Glass: most rays give no return, the rest come back from the room behind.
      if (hash_uniform(key, p.surface.object, 17) < 0.55) return false;
      t = std::min(t + 0.5 + 4.0 * hash_uniform(key, p.surface.object, 18), std::max(t, t1 - 0.05));
    }
  }
  const double sign = v[axis] > 0 ? -1.0 : 1.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (axis == 0) n = Eigen::Vector3d(p.cos_yaw, p.sin_yaw, 0) * sign;
  if (axis == 1) n = Eigen::Vector3d(-p.sin_yaw, p.cos_yaw, 0) * sign;
  if (axis == 2) n = Eigen::Vector3d(0, 0, sign);
  if (t >= t_max) return false;
  hit->t = t;
  hit->normal = n;
  hit->edge_distance = edge;
  hit->surface = p.surface;
  return true;
}

bool intersect_cylinder(const Primitive& p, const Ray& ray, double t_max, RayHit* hit) {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const double dx = o.x() - p.cx, dy = o.y() - p.cy, r = p.half_x;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = dx * d.x() + dy * d.y();
  const double c = dx * dx + dy * dy - r * r;
  if (c > 0.0 && a > 1e-12) {  // the side, seen from outside
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    const double t_side = (-b - std::sqrt(disc)) / a;
    if (t_side <= kEps || t_side >= t_max) return false;
    const double z = o.z() + t_side * d.z();
    if (z >= p.z_top && z <= p.z_bottom) {
      hit->t = t_side;
      hit->normal = Eigen::Vector3d(dx + t_side * d.x(), dy + t_side * d.y(), 0).normalized();
      hit->edge_distance = std::min(z - p.z_top, p.z_bottom - z);
      hit->surface = p.surface;
      return true;
    }
    if (z > p.z_bottom) return false;
  }
  if (d.z() > 0 && o.z() < p.z_top) {  // coming down on the top
    const double t = (p.z_top - o.z()) / d.z();
    const double px = dx + t * d.x(), py = dy + t * d.y();
    if (t > kEps && t < t_max && px * px + py * py <= r * r) {
      hit->t = t;
      hit->normal = Eigen::Vector3d(0, 0, -1);
      hit->edge_distance = r - std::sqrt(px * px + py * py);
      hit->surface = p.surface;
      return true;
    }
  }
  return false;
}

// Cyrus–Beck clipping of the ray against the width slab and the profile's edge half-planes, in the
// box's frame (u along yaw, v across, h up).
bool intersect_profile(const Primitive& p, const Ray& ray, double t_max, std::uint64_t key, RayHit* hit) {
  const double dx = ray.origin.x() - p.cx, dy = ray.origin.y() - p.cy;
  const Eigen::Vector3d& d = ray.direction;
  const double ou = dx * p.cos_yaw + dy * p.sin_yaw, ov = -dx * p.sin_yaw + dy * p.cos_yaw;
  const double oh = p.z_ground - ray.origin.z();
  const double du = d.x() * p.cos_yaw + d.y() * p.sin_yaw, dv = -d.x() * p.sin_yaw + d.y() * p.cos_yaw, dh = -d.z();
  double t0 = kEps, t1 = t_max;
  int entry = -2;  // −1: the width slab; k ≥ 0: profile edge k
  double entry_sign = 0.0;
  if (std::abs(dv) < 1e-12) {
    if (std::abs(ov) > p.half_y) return false;
  } else {
    double ta = (-p.half_y - ov) / dv, tb = (p.half_y - ov) / dv;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      entry = -1;
      entry_sign = dv > 0 ? -1.0 : 1.0;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const int n = p.profile_n;
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    // Outward normal of the counter-clockwise edge k → j: (dh_e, −du_e).
    const double nu = p.profile_h[j] - p.profile_h[k], nh = -(p.profile_u[j] - p.profile_u[k]);
    const double num = nu * (p.profile_u[k] - ou) + nh * (p.profile_h[k] - oh);  // n·(P − X0)
    const double den = nu * du + nh * dh;
    if (std::abs(den) < 1e-12) {
      if (num < 0) return false;  // parallel and outside
      continue;
    }
    const double t = num / den;
    if (den < 0) {  // entering
      if (t > t0) {
        t0 = t;
        entry = k;
      }
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  if (entry == -2 || t0 >= t_max) return false;  // origin inside, or entry before kEps
  Eigen::Vector3d normal;
  if (entry == -1) {
    normal = Eigen::Vector3d(-p.sin_yaw, p.cos_yaw, 0) * entry_sign;
  } else {
    const int j = (entry + 1) % n;
    const double nu = p.profile_h[j] - p.profile_h[entry], nh = -(p.profile_u[j] - p.profile_u[entry]);
    const double len = std::hypot(nu, nh);
    normal = Eigen::Vector3d(nu * p.cos_yaw / len, nu * p.sin_yaw / len, -nh / len);
  }
  // Distance from the hit to the nearest other boundary: the slab sides and the other edges.
  const double u = ou + t0 * du, v = ov + t0 * dv, h = oh + t0 * dh;
  if (p.glass_above > 0.0f && h > p.glass_above) {  // glass: no return, or one from the inside
    if (hash_uniform(key, p.surface.object, 19) < 0.55) return false;
    const double t_in = std::min(t0 + 0.3 + 1.2 * hash_uniform(key, p.surface.object, 20), std::max(t0, t1 - 0.05));
    hit->t = t_in;
    hit->normal = normal;
    hit->edge_distance = 0.0;
    hit->surface = p.surface;
    return true;
  }
  double edge = entry == -1 ? 1e9 : p.half_y - std::abs(v);
  for (int k = 0; k < n; ++k) {
    if (k == entry) continue;
    const int j = (k + 1) % n;
    const double nu = p.profile_h[j] - p.profile_h[k], nh = -(p.profile_u[j] - p.profile_u[k]);
    edge = std::min(edge, (nu * (p.profile_u[k] - u) + nh * (p.profile_h[k] - h)) / std::hypot(nu, nh));
  }
  hit->t = t0;
  hit->normal = normal;
  hit->edge_distance = std::max(0.0, edge);
  hit->surface = p.surface;
  return true;
}

bool intersect_ellipsoid(const Primitive& p, const Ray& ray, double t_max, std::uint64_t key, RayHit* hit) {
  const double zc = 0.5 * (p.z_top + p.z_bottom), b = 0.5 * (p.z_bottom - p.z_top), a = p.half_x;
  const double s = a / b;
  const Eigen::Vector3d q(ray.origin.x() - p.cx, ray.origin.y() - p.cy, (ray.origin.z() - zc) * s);
  const Eigen::Vector3d w(ray.direction.x(), ray.direction.y(), ray.direction.z() * s);
  const double A = w.squaredNorm(), B = q.dot(w), C = q.squaredNorm() - a * a;
  const double disc = B * B - A * C;
  if (disc < 0 || C < 0) return false;
  const double root = std::sqrt(disc);
  const double t_in = (-B - root) / A, t_out = (-B + root) / A;
  if (t_in <= kEps || t_in >= t_max) return false;
  double t = t_in;
  if (p.surface.flags & kPorous) {
    if (hash_uniform(key, p.surface.object, 31) < 0.3) return false;  // through a gap in the leaves
    const double depth = -0.35 * std::log(1.0 - hash_uniform(key, p.surface.object, 32));
    t = std::min(t_in + depth, 0.5 * (t_in + t_out));
    if (t >= t_max) return false;
  }
  const Eigen::Vector3d x = q + t * w;
  hit->t = t;
  hit->normal = Eigen::Vector3d(x.x(), x.y(), x.z() * s).normalized();
  if (hit->normal.dot(ray.direction) > 0) hit->normal = -hit->normal;
  hit->edge_distance = 1e9;
  hit->surface = p.surface;
  return true;
}

}  // namespace

double Primitive::footprint_radius() const {
  return shape == Shape::kBox || shape == Shape::kProfile ? std::hypot(half_x, half_y) : half_x;
}

Primitive make_box(const Eigen::Vector2d& centre, double yaw, double length, double width, double z_top,
                   double z_bottom, double z_ground, const Surface& surface) {
  Primitive p;
  p.shape = Shape::kBox;
  p.cx = centre.x();
  p.cy = centre.y();
  p.cos_yaw = std::cos(yaw);
  p.sin_yaw = std::sin(yaw);
  p.half_x = 0.5 * length;
  p.half_y = 0.5 * width;
  p.z_top = z_top;
  p.z_bottom = z_bottom;
  p.z_ground = z_ground;
  p.surface = surface;
  return p;
}

Primitive make_cylinder(const Eigen::Vector2d& centre, double radius, double z_top, double z_bottom, double z_ground,
                        const Surface& surface) {
  Primitive p = make_box(centre, 0.0, 2 * radius, 2 * radius, z_top, z_bottom, z_ground, surface);
  p.shape = Shape::kCylinder;
  return p;
}

Primitive make_ellipsoid(const Eigen::Vector2d& centre, double z_centre, double radius, double half_height,
                         double z_ground, const Surface& surface) {
  Primitive p = make_box(centre, 0.0, 2 * radius, 2 * radius, z_centre - half_height, z_centre + half_height,
                         z_ground, surface);
  p.shape = Shape::kEllipsoid;
  return p;
}

Primitive make_profiled_box(const Eigen::Vector2d& centre, double yaw, double width,
                            const std::vector<Eigen::Vector2d>& profile, double z_ground, const Surface& surface) {
  const int n = static_cast<int>(profile.size());
  if (n < 3 || n > kMaxProfileVertices) throw std::invalid_argument("profiled box: 3 to 8 profile vertices");
  double u_max = 0.0, h_min = 1e9, h_max = -1e9;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d e1 = profile[(k + 1) % n] - profile[k], e2 = profile[(k + 2) % n] - profile[(k + 1) % n];
    if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-9) throw std::invalid_argument("profiled box: profile not convex counter-clockwise");
    u_max = std::max(u_max, std::abs(profile[k].x()));
    h_min = std::min(h_min, profile[k].y());
    h_max = std::max(h_max, profile[k].y());
  }
  Primitive p = make_box(centre, yaw, 2 * u_max, width, z_ground - h_max, z_ground - h_min, z_ground, surface);
  p.shape = Shape::kProfile;
  p.profile_n = static_cast<std::uint8_t>(n);
  for (int k = 0; k < n; ++k) {
    p.profile_u[k] = static_cast<float>(profile[k].x());
    p.profile_h[k] = static_cast<float>(profile[k].y());
  }
  return p;
}

bool intersect(const Primitive& primitive, const Ray& ray, double t_max, std::uint64_t ray_key, RayHit* hit) {
  switch (primitive.shape) {
    case Shape::kBox: return intersect_box(primitive, ray, t_max, ray_key, hit);
    case Shape::kCylinder: return intersect_cylinder(primitive, ray, t_max, hit);
    case Shape::kEllipsoid: return intersect_ellipsoid(primitive, ray, t_max, ray_key, hit);
    case Shape::kProfile: return intersect_profile(primitive, ray, t_max, ray_key, hit);
  }
  return false;
}

}  // namespace steadymap::sim
