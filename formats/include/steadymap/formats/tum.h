#pragma once
// TUM trajectory files: one pose per line, "timestamp tx ty tz qx qy qz qw" (evo, TUM tools).
// Time stamps are written in seconds with microsecond precision; '#' lines are comments.
#include <string>

#include "steadymap/formats/pose.h"

namespace steadymap {

/// Positions farther than this from the origin on any axis are refused [m] (UTM coordinates are
/// below 1e7 m; beyond 1e9 m the squared differences of the metrics lose all precision).
inline constexpr double kMaxTumPosition = 1e9;

/// Reads a TUM file; throws InputError naming the file and line on malformed or unsorted rows and
/// on positions beyond kMaxTumPosition.
Trajectory read_tum(const std::string& path);
/// Writes a TUM file atomically (temporary file + rename).
void write_tum(const std::string& path, const Trajectory& trajectory);

}  // namespace steadymap
