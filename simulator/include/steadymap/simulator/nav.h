#pragma once
// The navigation files of a traversal, in the exact RobotCar formats (CONVENTIONS §1.4–1.5):
// gps/ins.csv (50 Hz, pose of the INS in UTM NED with noise, slow drift and a few spans that are
// not INS_SOLUTION_GOOD), gps/gps.csv (5 Hz, metre-level error), gt/radar_odometry.csv (4 Hz,
// SE(2) pose of the later radar frame in the earlier one, time = mid-sweep) and radar.timestamps.
#include <string>

#include <Eigen/Geometry>

#include "steadymap/formats/core/pose.h"
#include "steadymap/simulator/traversal.h"

namespace steadymap::sim {

/// The values of one ins.csv row exactly as written (parsed back from the text).
struct InsPose {
  Timestamp stamp_us = 0;
  double northing = 0, easting = 0, down = 0, roll = 0, pitch = 0, yaw = 0;
  /// se3(northing, easting, down, roll, pitch, yaw): T_utm_ins.
  Eigen::Isometry3d T_utm_ins() const;
};

struct NavFiles {
  std::string ins_csv, gps_csv, radar_odometry_csv, radar_timestamps;
  InsPose first_ins;  ///< the first row of ins.csv (always INS_SOLUTION_GOOD)
  int ins_rows = 0, ins_not_good = 0, gps_rows = 0, radar_rows = 0;
};

/// Exact header lines (without newline).
extern const char* const kInsHeader;
extern const char* const kGpsHeader;
extern const char* const kRadarOdometryHeader;

NavFiles make_nav_files(const Traversal& traversal, const NavConfig& config, std::uint64_t stream);

}  // namespace steadymap::sim
