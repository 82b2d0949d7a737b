#pragma once
// The pose of a sensor over time, the one way every job and converter places a scan:
//   T_world_sensor(t) = T_world_body(t) · T_body_sensor,
// with T_world_body interpolated (linear position, SLERP rotation) and t clamped to its time span.
// The body is whatever the pose source tracks: the radar (ground truth), the INS (odometry) or the
// Velodyne itself (the simulator's truth, T_body_sensor = identity).
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/sweep.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

class SensorTrajectory {
 public:
  SensorTrajectory() = default;
  SensorTrajectory(Trajectory T_world_body, const Eigen::Isometry3d& T_body_sensor)
      : T_world_body_(std::move(T_world_body)), T_body_sensor_(T_body_sensor) {}

  /// T_world_sensor at t, t clamped to [first, last] of the body trajectory (which must not be empty).
  Eigen::Isometry3d T_world_sensor(Timestamp t) const;
  /// True when t lies within the body trajectory's time span.
  bool covers(Timestamp t) const { return T_world_body_.covers(t); }
  /// True when the body samples around [a, b] leave a hole longer than max_gap_us.
  bool gap_between(Timestamp a, Timestamp b, Timestamp max_gap_us) const;

  const Trajectory& T_world_body() const { return T_world_body_; }
  Trajectory& T_world_body() { return T_world_body_; }
  const Eigen::Isometry3d& T_body_sensor() const { return T_body_sensor_; }

 private:
  Trajectory T_world_body_;
  Eigen::Isometry3d T_body_sensor_ = Eigen::Isometry3d::Identity();
};

/// The Velodyne's INS odometry: T_world_velo(t) = T_world_ins(t) · T_ins_velo, from the traversal's
/// gps/ins.csv in `world` and its extrinsics (extrinsics_dir empty: <traversal>/extrinsics, else the
/// SDK values). *not_good (optional) receives the rows left out as not INS_SOLUTION_GOOD.
/// Throws InputError when the file is missing or bad.
SensorTrajectory ins_odometry(const Traversal& traversal, const WorldFrame& world,
                              const std::string& extrinsics_dir, std::size_t* not_good = nullptr);

/// The points of `scan` in the sensor frame at the scan stamp, the sweep motion compensated with
/// the sensor's trajectory: p = T_world_sensor(stamp)⁻¹ · T_world_sensor(t_i) · p_sensor_i
/// (deskew_sweep; timing: scratch, computed here for scan_period_s).
void deskew_to_scan_stamp(const VelodyneScan& scan, const SensorTrajectory& trajectory, double scan_period_s,
                          SweepTiming* timing, std::vector<Eigen::Vector3f>* points_sensor);

}  // namespace steadymap
