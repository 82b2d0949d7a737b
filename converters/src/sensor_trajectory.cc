#include "steadymap/converters/sensor_trajectory.h"

#include <algorithm>

#include "steadymap/converters/extrinsics.h"

namespace steadymap {

Eigen::Isometry3d SensorTrajectory::T_world_sensor(Timestamp t) const {
  Eigen::Isometry3d T;
  T_world_body_.at(std::clamp(t, T_world_body_.first_stamp(), T_world_body_.last_stamp()), &T);
  return T * T_body_sensor_;
}

bool SensorTrajectory::gap_between(Timestamp a, Timestamp b, Timestamp max_gap_us) const {
  const auto& p = T_world_body_.poses();
  auto it = std::lower_bound(p.begin(), p.end(), a, [](const StampedPose& s, Timestamp t) { return s.stamp_us < t; });
  if (it != p.begin()) --it;
  for (; it + 1 != p.end() && it->stamp_us <= b; ++it) {
    if ((it + 1)->stamp_us - it->stamp_us > max_gap_us) return true;
  }
  return false;
}

SensorTrajectory ins_odometry(const Traversal& traversal, const WorldFrame& world,
                              const std::string& extrinsics_dir, std::size_t* not_good) {
  const InsLog log = traversal.read_ins();
  if (not_good) *not_good = log.not_good;
  Trajectory T_world_ins = ins_trajectory(log, world);
  return {std::move(T_world_ins), load_extrinsics(traversal.dir(), extrinsics_dir).T_ins_velo()};
}

void deskew_to_scan_stamp(const VelodyneScan& scan, const SensorTrajectory& trajectory, double scan_period_s,
                          SweepTiming* timing, std::vector<Eigen::Vector3f>* points_sensor) {
  timing->compute(scan, scan_period_s);
  const Eigen::Isometry3d T_sensor_world = trajectory.T_world_sensor(scan.stamp_us).inverse();
  deskew_sweep(scan, *timing, [&](Timestamp t) { return T_sensor_world * trajectory.T_world_sensor(t); }, points_sensor);
}

}  // namespace steadymap
