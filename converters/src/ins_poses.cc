#include "steadymap/converters/ins_poses.h"

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

Eigen::Isometry3d T_ned_ins(const InsRecord& r) {
  return se3_from_xyzrpy(r.northing, r.easting, r.down, r.roll, r.pitch, r.yaw);
}

void check_zone(const std::string& file, Timestamp stamp, const std::string& zone, const WorldFrame& world) {
  if (zone != world.utm_zone) {
    throw InputError(located(
        file, "stamp " + std::to_string(stamp),
        "expected UTM zone " + world.utm_zone + " (the world frame's, from " + world.source + "), found " + zone));
  }
}

}  // namespace

WorldFrame world_frame_from_ins(const InsLog& reference) {
  for (const InsRecord& r : reference.records) {
    if (!r.good) continue;
    WorldFrame w;
    w.T_ned_world = T_ned_ins(r);
    w.utm_zone = r.utm_zone;
    w.origin_ned = Eigen::Vector3d(r.northing, r.easting, r.down);
    w.origin_rpy = Eigen::Vector3d(r.roll, r.pitch, r.yaw);
    w.origin_stamp_us = r.stamp_us;
    w.source = "ins " + reference.path;
    return w;
  }
  throw InputError(located(reference.path, "",
                           "expected at least one INS_SOLUTION_GOOD row to define the world frame, found " +
                               std::to_string(reference.records.size()) + " rows, none good"));
}

WorldFrame world_frame_from_gps(const std::vector<GpsRecord>& reference, const std::string& source) {
  if (reference.empty())
    throw InputError(located(source, "", "expected at least one GPS fix to define the world frame, found none"));
  const GpsRecord& r = reference.front();
  WorldFrame w;
  w.origin_ned = Eigen::Vector3d(r.northing, r.easting, r.down);
  w.T_ned_world = Eigen::Isometry3d::Identity();
  w.T_ned_world.translation() = w.origin_ned;
  w.utm_zone = r.utm_zone;
  w.origin_stamp_us = r.stamp_us;
  w.source = "gps " + source;
  return w;
}

Trajectory ins_trajectory(const InsLog& log, const WorldFrame& world) {
  const Eigen::Isometry3d T_world_ned = world.T_ned_world.inverse();
  std::vector<StampedPose> poses;
  poses.reserve(log.records.size() - log.not_good);
  for (const InsRecord& r : log.records) {
    if (!r.good) continue;
    check_zone(log.path, r.stamp_us, r.utm_zone, world);
    poses.push_back({r.stamp_us, T_world_ned * T_ned_ins(r)});
  }
  if (poses.empty()) throw InputError(located(log.path, "", "expected INS_SOLUTION_GOOD rows for poses, found none"));
  return Trajectory(std::move(poses), log.path);
}

std::vector<StampedPosition> gps_positions(const std::vector<GpsRecord>& fixes, const WorldFrame& world,
                                           const std::string& source) {
  const Eigen::Isometry3d T_world_ned = world.T_ned_world.inverse();
  std::vector<StampedPosition> out;
  out.reserve(fixes.size());
  for (const GpsRecord& r : fixes) {
    check_zone(source, r.stamp_us, r.utm_zone, world);
    out.push_back({r.stamp_us, T_world_ned * Eigen::Vector3d(r.northing, r.easting, r.down)});
  }
  return out;
}

WorldFrame world_frame_of_map(const ArchiveMetadata& map, const std::string& archive_path) {
  if (map.georeference.utm_zone.empty()) {
    throw InputError(located(archive_path, "/frame utm_zone", "expected a georeferenced map (the INS odometry is in UTM), found none"));
  }
  WorldFrame w;
  const Eigen::Vector3d& o = map.georeference.origin_ned;
  const Eigen::Vector3d& r = map.georeference.origin_rpy;
  w.T_ned_world = se3_from_xyzrpy(o.x(), o.y(), o.z(), r.x(), r.y(), r.z());
  w.utm_zone = map.georeference.utm_zone;
  w.origin_ned = o;
  w.origin_rpy = r;
  w.source = "map " + archive_path;
  return w;
}

}  // namespace steadymap
