#pragma once
// The toy world's archive, drive, odometry and scans, built once per test process (the scans take
// about a second to simulate), plus a helper that runs a filter along the drive.
#include <functional>
#include <string>
#include <vector>

#include "steadymap/localizer/ndt_mcl.h"
#include "toy_world.h"

namespace steadymap::test {

struct ToyScenario {
  ToyWorld world;
  std::string archive;                          ///< Path of the toy archive.
  std::vector<Eigen::Isometry3d> drive;         ///< T_world_vehicle per scan.
  std::vector<Eigen::Isometry3d> odometry;      ///< odometry[k] = drifting T_prev_curr from scan k to k + 1.
  std::vector<std::vector<Eigen::Vector3f>> scans;  ///< scans[k] seen from drive[k] (vehicle frame).
};

const ToyScenario& toy_scenario();

/// One step of a run: the estimate after the update at scan k and the true pose then.
struct RunStep {
  std::size_t k = 0;
  LocalizationResult result;
  Pose2 truth;
  double position_error() const { return std::hypot(result.pose.x - truth.x, result.pose.y - truth.y); }
  double yaw_error() const { return std::abs(wrap_angle(result.pose.yaw - truth.yaw)); }
};

/// For k in [first, last): with j = truth_index(k) (default k), predicts with the odometry of the
/// step j−1 → j (the vehicle's own motion, also when it was carried from elsewhere) and updates
/// with the scan from drive[j].
std::vector<RunStep> run_along_drive(NdtMcl* mcl, std::size_t first, std::size_t last,
                                     const std::function<std::size_t(std::size_t)>& truth_index = {});

/// Root mean square of the position errors of steps [from, end).
double rmse(const std::vector<RunStep>& steps, std::size_t from);

}  // namespace steadymap::test
