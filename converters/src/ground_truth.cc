#include "steadymap/converters/ground_truth.h"

#include <algorithm>
#include <cmath>

#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

PoseSource resolve(const Traversal& traversal, PoseSource requested) {
  if (requested == PoseSource::kIns || requested == PoseSource::kGps) return requested;
  if (traversal.has_ins()) return PoseSource::kIns;
  if (traversal.has_gps()) return PoseSource::kGps;
  throw InputError(located(traversal.dir(), "", "expected UTM odometry (gps/ins.csv or gps/gps.csv), found neither"));
}

std::vector<StampedPosition> ins_radar_positions(const InsLog& log, const WorldFrame& world,
                                                 const Extrinsics& extrinsics) {
  const Trajectory T_world_ins = ins_trajectory(log, world);
  const Eigen::Isometry3d T_ins_radar = extrinsics.T_ins_radar();
  std::vector<StampedPosition> out;
  out.reserve(T_world_ins.size());
  for (const StampedPose& p : T_world_ins.poses())
    out.push_back({p.stamp_us, (p.T_world_body * T_ins_radar).translation()});
  return out;
}

}  // namespace

WorldFrame world_frame_of(const Traversal& reference) {
  if (reference.has_ins()) return world_frame_from_ins(reference.read_ins());
  if (reference.has_gps()) return world_frame_from_gps(reference.read_gps(), reference.gps_path());
  throw InputError(
      located(reference.dir(), "", "expected gps/ins.csv or gps/gps.csv to define the world frame, found neither"));
}

std::vector<StampedPosition> odometry_positions(const Traversal& traversal, PoseSource source,
                                                const WorldFrame& world, const Extrinsics& extrinsics,
                                                std::size_t* not_good) {
  *not_good = 0;
  if (resolve(traversal, source) == PoseSource::kIns) {
    const InsLog log = traversal.read_ins();
    *not_good = log.not_good;
    return ins_radar_positions(log, world, extrinsics);
  }
  return gps_positions(traversal.read_gps(), world, traversal.gps_path());
}

Trajectory with_ins_elevation(const Trajectory& T_world_radar_planar, const Trajectory& T_world_ins,
                              const Eigen::Isometry3d& T_ins_radar) {
  const auto& ins = T_world_ins.poses();
  if (ins.empty()) return T_world_radar_planar;
  std::vector<StampedPose> out;
  out.reserve(T_world_radar_planar.poses().size());
  for (const StampedPose& p : T_world_radar_planar.poses()) {
    Eigen::Isometry3d T_world_ins_t;
    T_world_ins.at(std::clamp(p.stamp_us, ins.front().stamp_us, ins.back().stamp_us), &T_world_ins_t);
    const Eigen::Isometry3d T_ins_based = T_world_ins_t * T_ins_radar;
    const Eigen::Matrix3d& R = T_ins_based.linear();  // R = Rz(yaw) · Ry(pitch) · Rx(roll)
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const Eigen::Matrix3d& G = p.T_world_body.linear();
    const double yaw = std::atan2(G(1, 0), G(0, 0));
    const Eigen::Vector3d& t = p.T_world_body.translation();
    out.push_back({p.stamp_us, se3_from_xyzrpy(t.x(), t.y(), T_ins_based.translation().z(), roll, pitch, yaw)});
  }
  return Trajectory(std::move(out), "ground truth with INS elevation");
}

GroundTruthResult align_ground_truth(const Traversal& traversal, const WorldFrame& world, const PoseOptions& options) {
  GroundTruthResult r;
  r.world = world;
  r.extrinsics = load_extrinsics(traversal.dir(), options.extrinsics_dir);
  r.odometry = resolve(traversal, options.align_to);
  r.odometry_file = r.odometry == PoseSource::kIns ? traversal.ins_path() : traversal.gps_path();
  const std::vector<StampedPosition> odometry =
      odometry_positions(traversal, r.odometry, r.world, r.extrinsics, &r.ins_not_good);
  r.odometry_samples = odometry.size();
  const Trajectory T_G_radar = chain_radar_odometry(traversal.read_radar_odometry());
  r.alignment = fit_se2_ceres(match_pairs(T_G_radar, odometry, options.alignment), options.alignment);
  r.T_world_radar = aligned_radar_trajectory(T_G_radar, r.alignment);
  if (r.odometry == PoseSource::kIns) {
    r.T_world_radar = with_ins_elevation(r.T_world_radar, ins_trajectory(traversal.read_ins(), r.world), r.extrinsics.T_ins_radar());
  }
  if (traversal.has_velodyne()) {
    r.T_world_velo = velodyne_trajectory(r.T_world_radar, r.extrinsics.T_radar_velo(), traversal.velodyne_stamps(), &r.scans_outside);
  }
  return r;
}

Trajectory ins_velodyne_trajectory(const Trajectory& T_world_ins, const Eigen::Isometry3d& T_ins_velo,
                                   const std::vector<Timestamp>& stamps, Timestamp max_gap_us) {
  const auto& poses = T_world_ins.poses();
  const SensorTrajectory velodyne(T_world_ins, T_ins_velo);
  std::vector<StampedPose> out;
  out.reserve(stamps.size());
  for (Timestamp t : stamps) {
    auto it = std::lower_bound(poses.begin(), poses.end(), t,
                               [](const StampedPose& p, Timestamp s) { return p.stamp_us < s; });
    const bool exact = it != poses.end() && it->stamp_us == t;
    const bool bracketed = it != poses.end() && it != poses.begin() && it->stamp_us - (it - 1)->stamp_us <= max_gap_us;
    if (!(exact || bracketed) || !velodyne.covers(t)) {
      throw InputError("INS poses: scan stamp " + std::to_string(t) +
                       " is not covered by INS_SOLUTION_GOOD poses at most " + std::to_string(max_gap_us) +
                       " µs apart");
    }
    out.push_back({t, velodyne.T_world_sensor(t)});
  }
  return Trajectory(std::move(out), "Velodyne INS poses");
}

}  // namespace steadymap
