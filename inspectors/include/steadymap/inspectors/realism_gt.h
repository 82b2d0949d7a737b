#pragma once
// The realism of a radar ground truth (gt/radar_odometry.csv, CONVENTIONS §1.5.1): whether its
// rows, chained, drift (a random walk) or stay within a bounded error of the truth (a differenced
// optimised trajectory, like the real one), and how much the rows jitter. Frames: the chained
// poses are in G, the radar frame of the first row's destination; a truth is T_world_radar(t) in
// any world frame (only its planar part x, y, yaw is used).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/converters/radar_odometry.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct GroundTruthRealismConfig {
  int window = 9;                 ///< rows of the centred moving mean the jitter is taken about (odd, ≥ 3)
  double closes_fraction = 0.01;  ///< without a truth, the route closes when the chained end lies within this share of its length of the start
  double moving_row = 0.5;        ///< m: jitter_hf counts the rows whose x is at least this (the vehicle moving, ≥ 2 m/s at 4 Hz)
  std::string validate() const;   ///< empty when valid, else the bad field
};

/// The statistics of one ground truth. NaN where a statistic does not exist (no truth, an open route).
struct GroundTruthRealism {
  std::size_t rows = 0;
  double length_m = 0;        ///< path length of the chained poses
  double end_to_start_m = 0;  ///< distance of the chained last pose from the first
  /// The route closes: with a truth, its last pose lies within closes_fraction · length of its first;
  /// without, the chained one does.
  bool closes = false;
  double closure_m, closure_per_km;  ///< end_to_start_m (and per km of length_m) where the route closes
  bool has_truth = false;
  /// The chained poses started at the true first pose: how far the last one lies from the truth
  /// (and per km of length_m); RMSE and maximum of the positions after the best rigid SE(2) fit.
  double drift_m, drift_per_km, aligned_rmse_m, aligned_max_m;
  std::size_t truth_poses = 0;  ///< chained poses the truth covers (the drift uses these)
  /// Robust σ (1.4826 · MAD) of the rows' x [m], y [m], yaw [rad] about their centred moving mean.
  Eigen::Vector3d jitter;
  Eigen::Vector3d jitter_ac1;  ///< lag-1 autocorrelation of those residuals
  /// Robust σ of the second difference of the moving rows (three consecutive rows with x ≥
  /// moving_row) / √6: σ itself for white rows, √(10/3) σ_j for rows that difference a white pose
  /// jitter σ_j; insensitive to smooth motion and to the share of time at rest.
  Eigen::Vector3d jitter_hf;
  GroundTruthRealism();
};

/// The statistics of `rows` (in order, chaining); `truth_T_world_radar` may be empty. Throws
/// InputError when the rows do not chain, std::invalid_argument on an invalid config.
GroundTruthRealism ground_truth_realism(const std::vector<RadarOdometryRecord>& rows, const Trajectory& truth_T_world_radar,
                                        const GroundTruthRealismConfig& config = {});

/// 1.4826 · median |v − median(v)| of the finite values; NaN when there are none.
double robust_sigma(std::vector<double> values);

/// The truth of a simulated traversal as radar poses: truth/poses_velodyne.tum (T_world_velo)
/// times T_velo_radar from the traversal's extrinsics. Empty when the folder has no truth/.
/// Throws InputError naming the file when it exists but cannot be read.
Trajectory read_truth_radar_poses(const std::string& traversal_dir);

}  // namespace steadymap
