#pragma once
// What the localizer reports after each step.
#include <cstddef>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

enum class LocalizationStatus {
  kUninitialized,  ///< No initialize_*() call yet.
  kInitializing,   ///< Particles not converged yet (e.g. right after a uniform initialisation).
  kTracking,       ///< Converged and the scans match the map.
  kLost,           ///< The scans stopped matching (or the filter never converged): recovery is re-seeding.
};

/// "uninitialized", "initializing", "tracking" or "lost".
const char* to_string(LocalizationStatus status);

/// The filter's estimate and its health.
struct LocalizationResult {
  LocalizationStatus status = LocalizationStatus::kUninitialized;
  std::string message;  ///< Why the status is what it is, and what the last step did (one line).
  /// Estimated vehicle pose in the map (world) frame: x, y, yaw from the particles (weighted mean,
  /// circular mean for yaw) or, when `refined`, from the refinement (RefinementConfig); roll and
  /// pitch from the odometry, z from the odometry with the refinement's corrections while tracking.
  Eigen::Isometry3d T_world_vehicle = Eigen::Isometry3d::Identity();
  Pose2 pose;  ///< The planar part of T_world_vehicle (x, y [m], yaw [rad], world frame).
  /// The particles' weighted mean (circular mean for yaw). With RefinementConfig::shift_particles
  /// (the default) the cloud was moved onto the refined pose, so this equals `pose` then.
  Pose2 particle_mean;
  /// `pose` is the local refinement of the update's particle mean against the last scan
  /// (RefinementConfig): set by an update whose fit was accepted; a predict() clears it.
  bool refined = false;
  /// Weighted covariance of (x, y, yaw) [m², m·rad, rad²]; yaw deviations wrapped around the mean.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double ess = 0.0;             ///< Effective sample size 1 / Σ w² of the last update's weights (≤ num_particles).
  std::size_t num_particles = 0;
  double match_fraction = 0.0;  ///< Share of scan cells with an inlier map match at the estimate.
  std::size_t scan_cells = 0;   ///< Scan cells used by the last update (after subsampling).
  std::size_t updates = 0;      ///< Updates that changed the weights since initialisation.
  bool resampled = false;       ///< The last update resampled.
};

}  // namespace steadymap
