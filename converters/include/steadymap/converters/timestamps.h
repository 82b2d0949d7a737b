#pragma once
// RobotCar "<sensor>.timestamps" files: one line per frame, "<unix_us> <chunk>".
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// One frame of a sensor: its time stamp and the download chunk it belongs to.
struct FrameStamp {
  Timestamp stamp_us = 0;  ///< UNIX µs (UTC); also the frame's file name (<stamp>.bin / .png)
  int chunk = 0;           ///< download chunk number (≥ 0)
};

/// Reads a .timestamps file. Throws InputError naming the file and line on a malformed line
/// (not exactly two base-10 integers), a negative chunk, a duplicate or non-increasing stamp, or
/// a file without any frame.
std::vector<FrameStamp> read_timestamps(const std::string& path);

/// Writes a .timestamps file atomically (the simulator uses this).
void write_timestamps(const std::string& path, const std::vector<FrameStamp>& frames);

}  // namespace steadymap
