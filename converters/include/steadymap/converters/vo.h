#pragma once
// RobotCar vo/vo.csv: stereo visual odometry, SE(3) increments with the same convention as the
// radar odometry (source = later frame, destination = earlier; (x, y, z, roll, pitch, yaw) = pose
// of the source frame in the destination frame, se3 = Rz(yaw)·Ry(pitch)·Rx(roll)).
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct VoRecord {
  Timestamp source_stamp_us = 0;        ///< the later frame
  Timestamp destination_stamp_us = 0;   ///< the earlier frame
  double x = 0, y = 0, z = 0;           ///< m, in the destination (stereo) frame
  double roll = 0, pitch = 0, yaw = 0;  ///< rad
};

const std::vector<std::string>& vo_csv_header();

/// Reads vo.csv. Throws InputError (file, line, column, expected, found) on a wrong header,
/// missing columns, garbage/NaN/Inf, a source stamp not after its destination, a broken chain,
/// or no rows.
std::vector<VoRecord> read_vo_csv(const std::string& path);

/// Chains to absolute poses T_G_stereo(t): identity at the first destination stamp, then
/// T(k+1) = T(k) · se3(row) at each source stamp.
Trajectory chain_vo(const std::vector<VoRecord>& records);

}  // namespace steadymap
