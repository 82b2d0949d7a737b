#pragma once
// Odometry for a sequence that has none (KITTI, PCD): the increments of its sensor poses with
// noise, integrated from the first pose, so the odometry drifts like a wheel or lidar odometry.
// Per scan k the increment T_prev_curr = T_world_sensor(k−1)⁻¹ · T_world_sensor(k) (sensor frame)
// gets, with d its horizontal length [m] and Δψ its yaw [rad]:
//   x, y   + N(0, (translation_per_m · d)²) each,
//   yaw    + N(0, (yaw_per_m · d + yaw_per_rad · |Δψ|)²)  (a rotation about the sensor's z axis);
// z, roll and pitch are the poses' own. The normals come from Box–Muller on counter-based
// uniforms of (seed, k), so the odometry is a pure function of the poses and the seed.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct OdometryNoiseConfig {
  double translation_per_m = 0.02;  ///< σ of the x and y increment per metre driven [m/m] (2 %)
  double yaw_per_m = 0.001;         ///< σ of the yaw increment per metre driven [rad/m]
  double yaw_per_rad = 0.02;        ///< σ of the yaw increment per radian turned [rad/rad]
  std::uint64_t seed = 1;           ///< the noise stream's seed
  /// "" when valid, else the bad field and why.
  std::string validate() const;
};

/// The noisy odometry T_world_sensor at `stamps` (strictly increasing, within the poses' span).
Trajectory odometry_from_poses(const SensorTrajectory& poses, const std::vector<Timestamp>& stamps, const OdometryNoiseConfig& config);

}  // namespace steadymap
