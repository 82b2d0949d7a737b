#include "steadymap/simulator/robotcar.h"

#include <cmath>
#include <stdexcept>

#include "steadymap/formats/core/pose.h"

namespace steadymap::sim {

const std::vector<Extrinsic>& robotcar_extrinsics() {
  static const std::vector<Extrinsic> values = {
      {"velodyne_left", {-0.60072, -0.34077, -0.26837, -0.0053948, -0.041998, -3.1337}},
      {"velodyne_right", {-0.61153, 0.55676, -0.27023, 0.0027052, -0.041999, -3.1357}},
      {"radar", {-0.71813, 0.12, -0.54479, 0, 0.05, 0}},
      {"ins", {-1.7132, 0.1181, 1.1948, -0.0125, 0.0400, 0.0050}},
      {"stereo", {0, 0, 0, 0, 0, 0}},
  };
  return values;
}

Eigen::Isometry3d T_stereo(const std::string& name) {
  for (const Extrinsic& e : robotcar_extrinsics()) {
    if (name == e.name) {
      const auto& v = e.xyzrpy;
      return se3_from_xyzrpy(v[0], v[1], v[2], v[3], v[4], v[5]);
    }
  }
  throw std::out_of_range("no extrinsics for sensor '" + name + "'");
}

Eigen::Vector3f hdl32_point(int laser, double range_m, double azimuth_rad) {
  const double el = kHdl32Elevations[static_cast<std::size_t>(laser)];
  const double ce = std::cos(el);
  return Eigen::Vector3d(std::sin(azimuth_rad) * ce * range_m, -std::cos(azimuth_rad) * ce * range_m,
                         std::sin(el) * range_m - kHdl32BaseToFire)
      .cast<float>();
}

Eigen::Vector3d hdl32_direction(int laser, double azimuth_rad) {
  return hdl32_direction(laser, std::sin(azimuth_rad), std::cos(azimuth_rad));
}

Eigen::Vector3d hdl32_direction(int laser, double sin_az, double cos_az) {
  static const auto table = [] {
    std::array<std::array<double, 2>, kHdl32Lasers> t{};
    for (int k = 0; k < kHdl32Lasers; ++k) t[k] = {std::cos(kHdl32Elevations[k]), std::sin(kHdl32Elevations[k])};
    return t;
  }();
  const auto& [ce, se] = table[static_cast<std::size_t>(laser)];
  return {sin_az * ce, -cos_az * ce, se};
}

namespace {

// Slab test of a ray against an axis-aligned box (stereo frame) within t_max.
bool hits_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
              double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return false;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

bool hits_own_vehicle(const Eigen::Vector3d& dir_velo) {
  static const Eigen::Isometry3d T = T_stereo("velodyne_left");
  static const Eigen::Vector3d origin = T * Eigen::Vector3d(0, 0, -kHdl32BaseToFire);
  const Eigen::Vector3d d = T.linear() * dir_velo;
  // Roof and roof rack (stereo frame, z down): the car body below the sensors.
  if (hits_box(origin, d, {-2.9, -0.82, 0.08}, {0.35, 0.82, kStereoHeight}, 3.0)) return true;
  // The right Velodyne and the radar mast.
  if (hits_box(origin, d, {-0.70, 0.47, -0.36}, {-0.52, 0.65, -0.10}, 3.0)) return true;
  return hits_box(origin, d, {-0.88, -0.05, -0.66}, {-0.55, 0.29, -0.42}, 3.0);
}

}  // namespace steadymap::sim
