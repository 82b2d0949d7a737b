#pragma once
// The Oxford Radar RobotCar vehicle as the simulator records it (CONVENTIONS §1): the SDK
// extrinsics (pose of each sensor in the stereo = vehicle frame: x forward, y right, z down) and
// the HDL-32E geometry (its constants: converters/hdl32e.h). The vehicle frame stands kStereoHeight
// above the ground.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/hdl32e.h"

namespace steadymap::sim {

/// One extrinsics file of the SDK: `x y z roll pitch yaw`, T_stereo_sensor.
struct Extrinsic {
  const char* name;  ///< file stem in extrinsics/ (e.g. "velodyne_left")
  std::array<double, 6> xyzrpy;
};

/// The SDK values of CONVENTIONS §1.6 plus the other SDK sensors, as shipped.
const std::vector<Extrinsic>& robotcar_extrinsics();
/// T_stereo_<name> from robotcar_extrinsics(); throws std::out_of_range for an unknown name.
Eigen::Isometry3d T_stereo(const std::string& name);

/// m, height of the stereo (vehicle) frame origin above the ground: puts the ground at z ≈ +1.9 m
/// in the Velodyne frame, as in the real scans.
constexpr double kStereoHeight = 1.65;

/// The point of a return in the sensor frame (z down), the SDK conversion:
/// x = sin(az)·cos(el)·r, y = −cos(az)·cos(el)·r, z = sin(el)·r − 0.090805, in double, then float.
/// Products grouped left to right ((sin(az)·cos(el))·r), unlike converters' hdl32_point
/// (sin(az)·(cos(el)·r)): about 1 float in 2·10^7 differs in its last bit, so the simulated .bin
/// files keep this order.
Eigen::Vector3f hdl32_point(int laser, double range_m, double azimuth_rad);

/// Unit direction of laser k at that azimuth in the sensor frame.
Eigen::Vector3d hdl32_direction(int laser, double azimuth_rad);
/// Same from sin and cos of the azimuth (cos and sin of the elevations are tabulated).
Eigen::Vector3d hdl32_direction(int laser, double sin_az, double cos_az);

/// True when a ray from the firing point of the left Velodyne in direction dir_velo (sensor
/// frame) hits the vehicle itself (roof, the other Velodyne, the radar) within 3 m: such firings
/// give no return.
bool hits_own_vehicle(const Eigen::Vector3d& dir_velo);

}  // namespace steadymap::sim
