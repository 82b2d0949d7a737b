#pragma once
// The world frame (paper eq. 3) and INS poses in it. World = the frame of the first GOOD INS pose
// of a reference traversal, so T_world_ins(t0) = I; the UTM zone and that pose are kept as the
// georeference. UTM north-east-down (NED) is the frame of ins.csv and gps.csv.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/gps.h"
#include "steadymap/converters/ins.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct WorldFrame {
  Eigen::Isometry3d T_ned_world = Eigen::Isometry3d::Identity();  ///< world points into UTM NED
  std::string utm_zone;                                           ///< e.g. "30U"
  Eigen::Vector3d origin_ned = Eigen::Vector3d::Zero();           ///< m, (northing, easting, down) of the origin
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();           ///< rad, (roll, pitch, yaw) of the origin
  Timestamp origin_stamp_us = 0;                                  ///< stamp of the record that defined it
  std::string source;                                             ///< "ins <file>" or "gps <file>"
};

/// World frame from the first INS_SOLUTION_GOOD row of the reference traversal's ins.csv.
/// Throws InputError when the log has no good row.
WorldFrame world_frame_from_ins(const InsLog& reference);
/// World frame for traversals without ins.csv: origin at the first GPS fix's position, axes
/// parallel to NED (yaw 0, level). Throws InputError on an empty log.
WorldFrame world_frame_from_gps(const std::vector<GpsRecord>& reference, const std::string& source = "gps.csv");

/// The world frame a map archive was built in, from its georeference (`/frame`). Throws
/// InputError naming `archive_path` when the map has none (it was built without INS or GPS).
WorldFrame world_frame_of_map(const ArchiveMetadata& map, const std::string& archive_path);

/// T_world_ins(t) = inv(T_ned_world) · se3(northing, easting, down, roll, pitch, yaw) over the
/// GOOD rows only (the log's not_good count says how many were left out). Throws InputError
/// when a row's UTM zone differs from the world's or no row is good.
Trajectory ins_trajectory(const InsLog& log, const WorldFrame& world);

/// A position at a time, used for odometry fixes without orientation.
struct StampedPosition {
  Timestamp stamp_us = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};
/// GPS fixes as positions in the world frame. Throws InputError on a UTM zone mismatch.
std::vector<StampedPosition> gps_positions(const std::vector<GpsRecord>& fixes, const WorldFrame& world,
                                           const std::string& source = "gps.csv");

}  // namespace steadymap
