#pragma once
// Ground removal for the dynamic filter, robust to sloped roads: the scan is cut into azimuth
// sectors and range bins around the sensor; walking each sector outwards, the lowest point of a
// bin extends the sector's ground line when its height stays within step_tolerance + max_slope ·
// Δrange of the last ground bin (so the line follows ramps but does not climb onto cars or walls).
// The ground height of a point is the line interpolated at its range; points less than
// ground_threshold above it are ground. O(N).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace steadymap {

struct GroundConfig {
  int sectors = 360;             ///< Azimuth sectors around the sensor.
  double bin_length = 1.0;       ///< Range bin length [m].
  double max_range = 80.0;       ///< Farther points are not ground-tested (treated as not ground, not clustered) [m].
  double sensor_height = 1.9;    ///< Prior height of the sensor above the ground [m] (RobotCar left Velodyne ≈ 1.9).
  double prior_tolerance = 0.25; ///< The first ground bin of a sector must lie within this (+ prior_slope · range) of the prior [m].
  double prior_slope = 0.04;     ///< Slope allowed between the vehicle and the first ground bin [m per m].
  double max_bin_span = 0.4;     ///< A bin whose points span more height than this (a vertical face) is no ground anchor [m].
  double max_slope = 0.08;       ///< Largest ground slope followed [m rise per m].
  double step_tolerance = 0.08;  ///< Height step allowed between consecutive ground bins, on top of the slope [m].
  double ground_threshold = 0.2; ///< Points less than this above the ground line are ground [m].
  std::string validate() const;
};

struct GroundResult {
  std::vector<float> height_above_ground;  ///< Per point [m]; NaN where no ground estimate (beyond max_range).
  std::vector<std::uint8_t> is_ground;     ///< Per point: 1 = ground.
};

/// The points in the level frame: origin at the sensor, axes of the world frame (z down),
/// p_level = R_world_sensor · p_sensor (only the rotation of T_world_sensor is used).
void level_points(const std::vector<Eigen::Vector3f>& p_sensor, const Eigen::Isometry3d& T_world_sensor,
                  std::vector<Eigen::Vector3f>* p_level);

/// Segments points given in the level frame: origin at the sensor, axes of the world frame, z DOWN
/// (every steadymap world frame is north-east-down-like), p_level = R_world_sensor · p_sensor.
void segment_ground(const std::vector<Eigen::Vector3f>& p_level, const GroundConfig& config, GroundResult* out);

}  // namespace steadymap
