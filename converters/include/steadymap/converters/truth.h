#pragma once
// The truth classes of a simulated traversal (the simulator's truth/README): one 3-byte record per
// point of velodyne_left/<stamp>.bin, same order, no header: uint8 true dynamic class (0 S, 1 E,
// 2 D, the DynamicClass values), uint16 LE true SemanticKITTI id. A real traversal has no truth/.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// <traversal_dir>/truth/velodyne_left/<stamp>.truth
std::string truth_classes_path(const std::string& traversal_dir, Timestamp stamp);

/// The truth of one simulated scan: per point its true class (0 S, 1 E, 2 D) and SemanticKITTI id.
struct ScanTruth {
  std::vector<std::uint8_t> classes;
  std::vector<std::uint32_t> ids;
};

/// The truth of each point of a scan of `expected` points. Throws InputError naming the file when
/// it cannot be opened, its size is not 3 · expected bytes, or a class byte is not 0, 1 or 2.
ScanTruth read_scan_truth(const std::string& path, std::size_t expected);

/// The true classes alone (read_scan_truth(path, expected).classes).
std::vector<std::uint8_t> read_truth_classes(const std::string& path, std::size_t expected);

}  // namespace steadymap
