#pragma once
// RobotCar gt/radar_odometry.csv: the ground truth, SE(2) increments of the radar frame
// (CONVENTIONS §1.5). Row i: source = the later scan, destination = the earlier one, (x, y, yaw) =
// pose of the source frame in the destination frame (x forward, y right, yaw clockwise seen from
// above, rotation [[c, −s], [s, c]]); row i's source is row i+1's destination.
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct RadarOdometryRecord {
  Timestamp source_stamp_us = 0;             ///< the later frame; pose time of the chained pose
  Timestamp destination_stamp_us = 0;        ///< the earlier frame
  double x = 0, y = 0;                       ///< m, source origin in the destination radar frame
  double yaw = 0;                            ///< rad, source heading in the destination frame
  Timestamp source_radar_stamp_us = 0;       ///< sweep start of the source scan
  Timestamp destination_radar_stamp_us = 0;  ///< sweep start of the destination scan
};

const std::vector<std::string>& radar_odometry_csv_header();

/// Reads radar_odometry.csv and checks it. Throws InputError (file, line, column, expected,
/// found) on a wrong header, missing columns, garbage/NaN/Inf, a z/roll/pitch that is not 0
/// (|v| > 1e-4), |yaw| > π, a source stamp not after its destination, a broken chain (source of
/// row i ≠ destination of row i+1), or no rows.
std::vector<RadarOdometryRecord> read_radar_odometry_csv(const std::string& path);
/// Writes records in the RobotCar layout (z, roll, pitch = 0), atomically.
void write_radar_odometry_csv(const std::string& path, const std::vector<RadarOdometryRecord>& records);

/// Chains the increments to absolute poses T_G_radar(t) of the radar frame, G = the radar frame at
/// the first row's destination stamp: pose 0 = identity at records[0].destination_stamp_us, then
/// T(k+1) = T(k) · T(x, y, yaw) at each row's source stamp (planar: rotations about z, z = 0).
/// Throws InputError when the records do not chain.
Trajectory chain_radar_odometry(const std::vector<RadarOdometryRecord>& records);

}  // namespace steadymap
