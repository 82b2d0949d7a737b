#pragma once
// The per-scan files of a traversal, byte for byte in the RobotCar layouts (CONVENTIONS §1.2–1.3,
// §2) plus the simulator's truth. All follow bin_order(scan): ring by ring, azimuth order.
//   velodyne_left/<stamp>.bin         float32 LE planar 4×N: x…, y…, z…, intensity… (sensor frame, z down)
//   velodyne_left/<stamp>.png         8-bit grey, 106 rows × columns: raw intensities, ranges, azimuths, stamps
//   velodyne_left_labels/<stamp>.label  uint32 LE per point: SemanticKITTI id (instance 0)
//   truth/velodyne_left/<stamp>.truth   3 bytes per point: uint8 true dynamic class (0 S, 1 E, 2 D),
//                                       uint16 LE true SemanticKITTI id; no header
// These write plain files (no fsync): the traversal folder is written under a temporary name and
// renamed into place when complete (see simulate.h). Errors throw InputError naming the file.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/simulator/lidar.h"

namespace steadymap::sim {

/// Writes bytes to path (created or truncated); throws InputError on failure.
void write_file(const std::string& path, const void* data, std::size_t size);
inline void write_file(const std::string& path, const std::string& text) { write_file(path, text.data(), text.size()); }

/// The points of the scan in .bin order, sensor frame (z down), as the SDK converts them.
std::vector<float> planar_points(const SimScan& scan, const std::vector<std::size_t>& order);
void write_velodyne_bin(const std::string& path, const SimScan& scan, const std::vector<std::size_t>& order);
/// The raw 106-row image, row-major (row r at [r · columns]).
std::vector<std::uint8_t> raw_image(const SimScan& scan);
/// `compression`: zlib level 0–9 (1 = fast).
void write_velodyne_png(const std::string& path, const SimScan& scan, int compression = 1);
void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels);
void write_truth(const std::string& path, const SimScan& scan, const std::vector<std::size_t>& order);

}  // namespace steadymap::sim
