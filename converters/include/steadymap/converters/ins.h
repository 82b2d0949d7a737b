#pragma once
// RobotCar gps/ins.csv (NovAtel SPAN INS, 50 Hz), CONVENTIONS §1.4. Angles in radians, body → NED.
#include <cstddef>
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// The status that makes a row usable for poses; every other status is flagged (good = false).
constexpr const char* kInsSolutionGood = "INS_SOLUTION_GOOD";

/// One row of ins.csv.
struct InsRecord {
  Timestamp stamp_us = 0;                      ///< UNIX µs (the file's 19-char zero-padded field, base 10)
  std::string status;                          ///< ins_status, e.g. INS_SOLUTION_GOOD, INS_ALIGNING
  bool good = false;                           ///< status == INS_SOLUTION_GOOD
  double latitude = 0, longitude = 0;          ///< deg
  double altitude = 0;                         ///< m
  double northing = 0, easting = 0, down = 0;  ///< m, UTM north-east-down
  std::string utm_zone;                        ///< e.g. "30U"
  double v_north = 0, v_east = 0, v_down = 0;  ///< m/s
  double roll = 0, pitch = 0, yaw = 0;         ///< rad, body → NED
};

/// All rows of an ins.csv, good or not; not_good counts the rows with good == false.
struct InsLog {
  std::vector<InsRecord> records;
  std::size_t not_good = 0;
  std::string path;  ///< the file read, for messages
};

/// The exact ins.csv header.
const std::vector<std::string>& ins_csv_header();

/// Reads ins.csv. Throws InputError (file, line, column, expected, found) on a wrong header, a row
/// with missing or extra columns, a number that is not a finite decimal, a non-increasing or
/// duplicate stamp, an angle outside [−2π, 2π], or a file without rows.
InsLog read_ins_csv(const std::string& path);
/// Writes records in the exact RobotCar layout (stamps zero-padded to 19 characters), atomically.
void write_ins_csv(const std::string& path, const std::vector<InsRecord>& records);

}  // namespace steadymap
