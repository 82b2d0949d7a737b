#pragma once
// RobotCar gps/gps.csv (consumer GPS, 5 Hz), CONVENTIONS §1.4.
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// One fix.
struct GpsRecord {
  Timestamp stamp_us = 0;  ///< UNIX µs (19-char zero-padded field, base 10)
  int num_satellites = 0;
  double latitude = 0, longitude = 0, altitude = 0;                    ///< deg, deg, m
  double latitude_sigma = 0, longitude_sigma = 0, altitude_sigma = 0;  ///< m
  double northing = 0, easting = 0, down = 0;                          ///< m, UTM north-east-down
  std::string utm_zone;                                                ///< e.g. "30U"
};

/// The exact gps.csv header.
const std::vector<std::string>& gps_csv_header();

/// Reads gps.csv. Throws InputError (file, line, column, expected, found) on a wrong header,
/// missing/extra columns, garbage, NaN/Inf, a negative sigma or satellite count, a non-increasing
/// or duplicate stamp, or no rows.
std::vector<GpsRecord> read_gps_csv(const std::string& path);
/// Writes fixes in the exact RobotCar layout, atomically.
void write_gps_csv(const std::string& path, const std::vector<GpsRecord>& records);

}  // namespace steadymap
