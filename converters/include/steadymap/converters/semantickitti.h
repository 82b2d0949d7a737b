#pragma once
// SemanticKITTI scans and labels (CONVENTIONS §2). Also the label files of a RobotCar traversal
// (<traversal>/velodyne_left_labels/<stamp>.label: one uint32 per point, in .bin order).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

/// A KITTI scan: float32 interleaved N×4 [x, y, z, remission], x forward, y left, z UP.
struct SemanticKittiScan {
  std::vector<Eigen::Vector3f> points_sensor;  ///< m, sensor frame (z up)
  std::vector<float> remission;
  std::size_t size() const { return points_sensor.size(); }
};

/// Reads a KITTI .bin. Throws InputError (file, byte offset, expected, found) on a size that is
/// not 16·N with N ≥ 1, or a NaN/Inf value.
SemanticKittiScan read_semantickitti_bin(const std::string& path);

/// Reads a .label file: uint32 LE per point. Throws InputError when the size is not 4·N or
/// N ≠ expected_count ("expected <n> labels (one per scan point), found <m>").
std::vector<std::uint32_t> read_labels(const std::string& path, std::size_t expected_count);
/// Writes labels atomically.
void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels);

/// The semantic class of a label value (lower 16 bits), e.g. 10 car, 252 moving car.
constexpr std::uint32_t semantic_of(std::uint32_t label) { return label & 0xFFFFu; }
/// The instance id (upper 16 bits).
constexpr std::uint32_t instance_of(std::uint32_t label) { return label >> 16; }

}  // namespace steadymap
