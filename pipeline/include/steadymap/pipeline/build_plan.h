#pragma once
// The build plan: what a build will read — per traversal its scans with poses, the pose function used
// for deskewing, and whether labels exist; plus the world frame.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <memory>

#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/source.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/pipeline/labels.h"
#include "steadymap/pipeline/map_build.h"
#include "steadymap/converters/sensor_trajectory.h"

namespace steadymap::build {

struct TraversalPlan {
  std::string dir, name;
  std::shared_ptr<const Source> source;  ///< The sequence (robotcar, kitti or pcd: source.h).
  std::uint64_t content_digest = 0;      ///< Which recording it is (source_identity.h).
  std::vector<Timestamp> stamps;  ///< Scans with a pose, in order.
  std::uint64_t without_pose = 0; ///< Scans outside the pose source's time span.
  SensorTrajectory poses;         ///< Pose source: T_world_velo(t) = T_world_body(t) · T_body_velo.
  TraversalLabels labels;         ///< Where the scans' labels come from (--labels).
  bool labelled = false;          ///< Every used scan has a label (a file, or the auto labeller).
  std::string poses_used;         ///< In words, for the summary and provenance.
  /// Scans already motion compensated (kitti, pcd): every point placed with the pose at the scan
  /// stamp; else (RobotCar) deskewed, or placed with the mid-sweep pose.
  bool compensated = false;
  /// Odometry for the dynamic filter (paper: cluster centroids placed with the odometry): the INS
  /// (6-DoF) when gps/ins.csv exists, else the map's poses.
  SensorTrajectory ins;           ///< T_world_velo(t) = T_world_ins(t) · T_ins_velo, when has_ins.
  bool has_ins = false;
  std::string odometry_used;
  TraversalPlan(const std::string& d, const SourceOptions& o) : dir(d), source(open_source(d, o)), compensated(source->motion_compensated()) {}
  /// The stamp whose pose stands for the whole sweep: the scan stamp when compensated, else mid-sweep.
  Timestamp sweep_stamp(Timestamp s, double scan_period) const { return compensated ? s : s + static_cast<Timestamp>(scan_period * 5e5); }
  /// T_world_velo at t (clamped to the pose source's span).
  Eigen::Isometry3d pose(Timestamp t) const { return poses.T_world_sensor(t); }
  /// T_world_velo at t from the odometry (clamped to its span).
  Eigen::Isometry3d odometry_pose(Timestamp t) const { return has_ins ? ins.T_world_sensor(t) : pose(t); }
};

struct Plan {
  WorldFrame world;
  std::vector<TraversalPlan> traversals;
  std::uint64_t total_scans = 0;
  /// Global scan index → (traversal, scan).
  std::pair<std::size_t, std::size_t> locate(std::uint64_t global) const;
};

/// Opens the traversals, computes their poses, resolves their labels and checks that δm's label
/// needs are met.
Plan make_plan(const BuildOptions& options);

}  // namespace steadymap::build
