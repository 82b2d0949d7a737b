// The SDK's raw → point-cloud conversion (velodyne.py: velodyne_raw_to_pointcloud), in double
// precision and in the SDK's evaluation order, rounded to float at the end so that it reproduces
// the .bin files bit for bit.
#include <cmath>

#include "steadymap/converters/velodyne.h"

namespace steadymap {

Eigen::Vector3f hdl32_point(int laser, double range_m, double azimuth_rad) {
  const double el = kHdl32Elevations[laser];
  const double xy = std::cos(el) * range_m;
  const double z = std::sin(el) * range_m - kHdl32BaseToFire;
  return Eigen::Vector3f(static_cast<float>(std::sin(azimuth_rad) * xy),
                         static_cast<float>(-std::cos(azimuth_rad) * xy), static_cast<float>(z));
}

namespace {

double azimuth_rad(std::uint16_t raw) { return static_cast<double>(raw) * (2.0 * M_PI) / 36000.0; }
double range_m(std::uint16_t raw) { return static_cast<double>(raw) * kHdl32RangeResolution; }

}  // namespace

bool hdl32_return_of(const Eigen::Vector3f& p_sensor, Hdl32Return* out) {
  const int laser = hdl32_ring_of(p_sensor);
  if (laser < 0) return false;
  const double x = p_sensor.x(), y = p_sensor.y(), z = p_sensor.z();
  const double r = std::hypot(std::hypot(x, y), z + kHdl32BaseToFire);
  const long range_raw = std::lround(r / kHdl32RangeResolution);
  if (range_raw > 0xFFFF) return false;
  double az = std::atan2(x, -y);  // x = sin(az)·xy, y = −cos(az)·xy
  if (az < 0) az += 2.0 * M_PI;
  out->laser = laser;
  out->range_raw = static_cast<std::uint16_t>(range_raw);
  out->azimuth_raw = static_cast<std::uint16_t>(std::lround(az / kHdl32AzimuthResolution) % 36000);
  return true;
}

VelodyneScan hdl32_scan_from_raw(const VelodyneRaw& raw) {
  const std::size_t n = raw.columns();
  VelodyneScan scan;
  for (int k = 0; k < 32; ++k) {  // ring-major, like numpy's x[valid].reshape(-1)
    for (std::size_t c = 0; c < n; ++c) {
      const double r = range_m(raw.range[k * n + c]);
      if (!(r > kVelodyneMinRange)) continue;
      scan.points_sensor.push_back(hdl32_point(k, r, azimuth_rad(raw.azimuth[c])));
      scan.intensity.push_back(static_cast<float>(raw.intensity[k * n + c]));
      scan.ring.push_back(static_cast<std::uint8_t>(k));
      scan.point_stamps_us.push_back(raw.column_stamps_us[c]);
    }
  }
  return scan;
}

VelodyneScan read_velodyne_png(const std::string& path) {
  VelodyneScan scan = hdl32_scan_from_raw(read_velodyne_raw_png(path));
  scan.stamp_us = stamp_from_filename(path);
  return scan;
}

}  // namespace steadymap
