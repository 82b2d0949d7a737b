#pragma once
// Local refinement of the filter's estimate: the pose (x, y, ψ) near the particles' weighted mean,
// and the vehicle's z (which the odometry carries and which drifts with it),
// that best explains the current scan, by iteratively reweighted least squares on point-to-
// distribution pairs (the scan's voxel means against the map's Gaussians, each pair weighted by
// the Gaussian kernel exp(−d2·l/2) of the NDT-MCL score), with the particle cloud's covariance as
// a prior so that directions the scan does not constrain (a straight street) stay at the mean.
// NdtMcl reports the result and shifts its cloud by the correction (RefinementConfig).
//
// Why: the weighted mean of a few hundred particles scored on ~150 scan cells wanders by the
// cloud's spread (~0.1–0.3 m); a fit of the whole scan started there is centimetre-accurate where
// the scan constrains the pose (what scan matchers such as PCL NDT report).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "measurement_model.h"
#include "steadymap/formats/core/pose.h"
#include "steadymap/localizer/ndt_map_view.h"
#include "steadymap/localizer/ndt_mcl_config.h"
#include "worker_pool.h"

namespace steadymap::internal {

struct RefinedPose {
  Pose2 pose;             ///< The refined pose, or the start when not accepted.
  double dz = 0.0;        ///< Correction of the vehicle's z (from the odometry) when accepted [m].
  bool accepted = false;  ///< Within the allowed correction and not worse in the filter's own score.
  std::size_t iterations = 0;
  std::size_t pairs = 0;  ///< Scan–map pairs of the last iteration.
  const char* why = "";   ///< Why it was rejected.
};

/// Scan points (voxel means, vehicle frame) rotated by the shared roll and pitch and lifted to the
/// vehicle's z, as PreparedScanCell::a: a pose only adds its yaw rotation and (x, y).
/// At most max_points of them (0: all), every (total / max_points)-th.
std::vector<Eigen::Vector3d> prepare_points(const std::vector<Eigen::Vector3d>& points_vehicle,
                                            const SharedAttitude& attitude, std::size_t max_points);

/// Refines `start` (world frame) against the map's own resolution. `prior_covariance`: the
/// cloud's covariance of (x, y, ψ) (the config's minimum standard deviations are added);
/// `points`: from prepare_points; `score_model` judges acceptance on `scored_scan` (the filter's
/// scan cells). Sums run over fixed blocks of points in order, so the result does not depend on
/// the pool's thread count; the blocks run on the pool from `parallel_from` points on (below,
/// waking its threads costs more than it saves), else on the caller's thread.
RefinedPose refine_pose(const Pose2& start, const Eigen::Matrix3d& prior_covariance, const std::vector<Eigen::Vector3d>& points,
                        const std::vector<PreparedScanCell>& scored_scan, const NdtMapView& map,
                        const MeasurementConfig& measurement, const RefinementConfig& config,
                        const MeasurementModel& score_model, WorkerPool* pool, std::size_t parallel_from = 2000);

/// The vehicle's height error from the ground alone, for a search (whose x, y are metres off, on
/// ground that is locally flat): each horizontal scan cell (prepared, placed at `pose`) is paired
/// with the flat map cell in its column whose mean is nearest in z, within ±search_z; returns the
/// median of (map z − scan z) over the pairs, or NaN with fewer than min_pairs of them [m].
double ground_height_offset(const Pose2& pose, const std::vector<PreparedScanCell>& ground_cells, const NdtMapView& map,
                            double search_z, std::size_t min_pairs = 10);

}  // namespace steadymap::internal
