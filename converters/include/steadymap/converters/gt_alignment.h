#pragma once
// Ground-truth alignment (paper §V-B): the chained radar ground truth starts at the origin of its
// own frame G; the SE(2) transform T_world_G that minimises the RMSE between the 2D translations
// of the transformed ground truth and the UTM odometry (INS or GPS, already in the world frame) at
// matched time stamps puts it into the world frame. Solved with Ceres (optionally with a robust
// loss) and, for cross-checking, in closed form (2D Kabsch/Umeyama without scale).
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/ins_poses.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

enum class RobustLoss { kNone, kHuber, kCauchy };

struct AlignmentOptions {
  RobustLoss loss = RobustLoss::kNone;  ///< robust loss on each pair's 2D residual
  double loss_scale_m = 2.0;            ///< m, scale of the Huber/Cauchy loss
  Timestamp from_us = 0;                ///< only pairs with stamps ≥ from_us (0: no bound)
  Timestamp to_us = 0;                  ///< only pairs with stamps ≤ to_us (0: no bound)
  Timestamp max_gap_us = 1000000;       ///< µs, odometry samples bracketing a GT stamp must be closer
  int max_iterations = 100;             ///< Ceres iterations
  bool fit_height = true;               ///< z of the aligned GT = mean odometry z over the pairs (else 0)
  /// Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// One matched stamp: the ground-truth position (frame G) and the odometry position (world).
struct AlignmentPair {
  Timestamp stamp_us = 0;
  Eigen::Vector2d p_G = Eigen::Vector2d::Zero();      ///< m, GT radar position in frame G
  Eigen::Vector2d p_world = Eigen::Vector2d::Zero();  ///< m, odometry position in the world frame
  double z_world = 0;                                 ///< m, odometry height in the world frame
};

struct AlignmentResult {
  Pose2 T_world_G;            ///< the SE(2) fit
  double z_world_m = 0;       ///< height given to the aligned GT (see AlignmentOptions::fit_height)
  double rmse_m = 0;          ///< RMSE of the 2D residuals over all pairs (no robust weighting)
  double initial_rmse_m = 0;  ///< the same at the initial guess (identity)
  std::size_t num_pairs = 0;
  bool converged = false;  ///< Ceres reported CONVERGENCE
  int iterations = 0;
  std::string message;  ///< Ceres' brief report
  /// The 3D transform: rotation about z by T_world_G.yaw, translation (x, y, z_world_m).
  Eigen::Isometry3d T_world_G_3d() const;
};

/// Pairs at every GT pose stamp (within the options' window) where the odometry positions
/// bracket the stamp within max_gap_us; the odometry position is interpolated linearly.
/// T_G_radar: chained GT (frame G); odometry_world: positions in the world frame, sorted.
std::vector<AlignmentPair> match_pairs(const Trajectory& T_G_radar, const std::vector<StampedPosition>& odometry_world,
                                       const AlignmentOptions& options);

/// Ceres fit of T_world_G from the identity. Throws InputError with fewer than 2 pairs or bad options.
AlignmentResult fit_se2_ceres(const std::vector<AlignmentPair>& pairs, const AlignmentOptions& options);
/// Closed-form least-squares SE(2) (2D Kabsch, no scale). Throws InputError with fewer than 2 pairs.
Pose2 fit_se2_closed_form(const std::vector<AlignmentPair>& pairs);
/// RMSE (m) of ‖T·p_G − p_world‖ over the pairs.
double alignment_rmse(const std::vector<AlignmentPair>& pairs, const Pose2& T_world_G);

/// T_world_radar(t) = T_world_G_3d · T_G_radar(t) at every GT stamp.
Trajectory aligned_radar_trajectory(const Trajectory& T_G_radar, const AlignmentResult& alignment);
/// T_world_velo(t) = T_world_radar(t) · T_radar_velo at each stamp (interpolated). Stamps outside
/// the ground truth's time span: with `outside`, left out and counted there (the Velodyne log may
/// begin before the radar's first sweep or end after its last); without, an InputError naming the
/// first. An InputError also when no stamp lies within the span.
Trajectory velodyne_trajectory(const Trajectory& T_world_radar, const Eigen::Isometry3d& T_radar_velo,
                               const std::vector<Timestamp>& stamps, std::size_t* outside = nullptr);
/// Sum of the distances between consecutive positions (m).
double path_length(const Trajectory& trajectory);

}  // namespace steadymap
