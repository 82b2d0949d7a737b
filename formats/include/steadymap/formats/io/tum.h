#pragma once
// TUM trajectory files: one pose per line, "timestamp tx ty tz qx qy qz qw" (evo, TUM tools).
// Time stamps are written in seconds with microsecond precision; '#' lines are comments.
#include <string>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// Reads a TUM file; throws InputError naming the file and line on malformed or unsorted rows and
/// on positions beyond kMaxCoordinate_m (pose.h).
Trajectory read_tum(const std::string& path);
/// Writes a TUM file atomically (temporary file + rename).
void write_tum(const std::string& path, const Trajectory& trajectory);

}  // namespace steadymap
