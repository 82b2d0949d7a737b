#pragma once
// Trajectory metrics (CONVENTIONS §5, Sturm et al. 2012): ATE RMSE without alignment (the map frame
// is the reference) and RPE RMSE between consecutive estimates, after associating each estimate with
// the reference interpolated at its time stamp; when the filter converged and the error after it.
// Used by localize, the experiment's runner and `steadymap evaluate` (inspectors/evaluation.h).
#include <cstddef>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct EvaluationConfig {
  double convergence_threshold = 1.0;   ///< Translation error under which the filter counts as converged [m].
  double convergence_window = 3.0;      ///< ... and must stay under it for this long [s]; leaving it for this long undoes it.
};

struct EvaluationResult {
  std::size_t estimates = 0;            ///< Poses in the estimate file.
  std::size_t associated = 0;           ///< Estimates whose stamp the reference covers.
  double ate_rmse = 0;                  ///< RMSE of ‖t_est − t_ref‖ over associated poses [m].
  double ate_mean = 0, ate_max = 0;     ///< [m]
  /// RMSE of the horizontal part ‖(t_est − t_ref)_xy‖ [m]: planar localisers (NDT-MCL) estimate
  /// x, y and take z mostly from the odometry, so their z error is largely the odometry's.
  double ate_xy_rmse = 0;
  double ate_rmse_converged = 0;        ///< ATE RMSE from the convergence time on [m].
  double ate_xy_rmse_converged = 0;     ///< Its horizontal part [m] (to compare with trackers started at the pose).
  double rpe_rmse = 0;                  ///< Translational RPE RMSE between consecutive estimates [m].
  double rpe_yaw_rmse = 0;              ///< Rotational RPE RMSE between consecutive estimates [rad].
  bool converged = false;               ///< The error fell under the threshold and stayed there for the window.
  double convergence_time = 0;          ///< Seconds from the first associated estimate to convergence.
  std::vector<double> errors;           ///< Per associated estimate, ‖t_est − t_ref‖ [m].
};

/// Associates and scores. Throws InputError when nothing can be associated.
EvaluationResult evaluate_trajectory(const Trajectory& estimate, const Trajectory& reference,
                                     const EvaluationConfig& config = {});

}  // namespace steadymap
