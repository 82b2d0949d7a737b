#pragma once
// A tiny known world for localisation tests and the benchmark: a 4×4 grid of box buildings with
// irregular sizes (so no two places look alike), some poles, a simulated 32-ring lidar with
// occlusion, and a drive along the roads with ground truth and drifting odometry.
// Frames: world x, y horizontal, z down (as the RobotCar world); walls stand on the ground z = 0
// and reach up to z = −wall_height; the vehicle frame is x forward, y right, z down, with the lidar
// at its origin, `sensor_height` above the ground.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap::test {

/// A vertical wall over the segment a–b (world xy).
struct Wall {
  Eigen::Vector2d a, b;
};

struct ToyWorld {
  std::vector<Wall> walls;
  double wall_height = 10.0;   ///< [m]
  double sensor_height = 1.8;  ///< Lidar above the ground [m]; vehicle z = −sensor_height.
  double voxel_size = 0.6;     ///< [m]
  double tile_size = 40.0;     ///< Submap side in x and y [m] (small, so the map has 3 × 3 submaps).
  bool ground = false;         ///< Also a flat ground (z = 0) in the map and in the scans.
};

/// The default world (deterministic), spanning about [−5, 97] m in x and y.
ToyWorld make_toy_world();

/// Writes the world's NDT-OM archive: walls sampled every 5 cm with 2 cm noise, one NdtCell per
/// voxel with log-odds 0.405·n. Also writes `free_cells` cells with negative log-odds (a "ghost
/// wall" at x = −3) which a localizer must ignore. Returns the metadata written.
ArchiveMetadata write_toy_archive(const ToyWorld& world, const std::string& path, int free_cells = 20);

/// A simulated scan from T_world_vehicle: 32 rings between −30° and +10° elevation, `azimuths`
/// beams per ring, hits on walls up to max_range, range noise σ = 2 cm. Points in the vehicle frame.
std::vector<Eigen::Vector3f> simulate_scan(const ToyWorld& world, const Eigen::Isometry3d& T_world_vehicle,
                                           unsigned seed, int azimuths = 360, double max_range = 60.0);

/// A drive along the roads: poses every `step` metres (world frame), starting at the first pose.
std::vector<Eigen::Isometry3d> toy_drive(const ToyWorld& world, double step = 0.5);

/// Odometry increments T_prev_curr of the drive with a systematic error: translation scaled by
/// (1 + scale_error) and yaw_bias [rad] added to each increment's yaw.
std::vector<Eigen::Isometry3d> drifting_odometry(const std::vector<Eigen::Isometry3d>& drive, double scale_error = 0.02,
                                                 double yaw_bias = 0.0005);

/// A pose on the ground at (x, y) with heading yaw (world frame).
Eigen::Isometry3d vehicle_pose(const ToyWorld& world, double x, double y, double yaw);

}  // namespace steadymap::test
