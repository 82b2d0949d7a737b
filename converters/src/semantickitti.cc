#include "steadymap/converters/semantickitti.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {

SemanticKittiScan read_semantickitti_bin(const std::string& path) {
  const std::vector<char> bytes = detail::read_file_bytes(path, "SemanticKITTI .bin scan", 16 * kMaxScanPoints);
  if (bytes.empty() || bytes.size() % 16 != 0) {
    throw InputError(located(path, "file size",
                             "expected 16·N bytes with N ≥ 1 (interleaved float32 x, y, z, remission), found " +
                                 std::to_string(bytes.size()) + " bytes"));
  }
  const std::size_t n = bytes.size() / 16;
  SemanticKittiScan scan;
  scan.points_sensor.resize(n);
  scan.remission.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    float v[4];
    std::memcpy(v, bytes.data() + 16 * i, 16);
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(v[c])) {
        throw InputError(located(path,
                                 "byte offset " + std::to_string(16 * i + 4 * c) + " (point " + std::to_string(i) + ")",
                                 "expected a finite float32, found " + std::to_string(v[c])));
      }
    }
    scan.points_sensor[i] = Eigen::Vector3f(v[0], v[1], v[2]);
    scan.remission[i] = v[3];
  }
  return scan;
}

std::vector<std::uint32_t> read_labels(const std::string& path, std::size_t expected_count) {
  const std::vector<char> bytes = detail::read_file_bytes(path, "label file", 4 * kMaxScanPoints);
  if (bytes.size() % 4 != 0) {
    throw InputError(located(
        path, "file size", "expected 4·N bytes (uint32 per point), found " + std::to_string(bytes.size()) + " bytes"));
  }
  if (bytes.size() / 4 != expected_count) {
    throw InputError(located(path, "label count",
                             "expected " + std::to_string(expected_count) + " labels (one per scan point), found " +
                                 std::to_string(bytes.size() / 4)));
  }
  std::vector<std::uint32_t> labels(expected_count);
  if (expected_count > 0) std::memcpy(labels.data(), bytes.data(), bytes.size());
  return labels;
}

void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(labels.data()), static_cast<std::streamsize>(labels.size() * 4));
    if (!out.flush()) throw InputError(located(path, "", "write failed"));
  });
}

}  // namespace steadymap
