#include "steadymap/converters/truth.h"

#include <filesystem>

#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {

std::string truth_classes_path(const std::string& traversal_dir, Timestamp stamp) {
  return (std::filesystem::path(traversal_dir) / "truth/velodyne_left" / (std::to_string(stamp) + ".truth")).string();
}

ScanTruth read_scan_truth(const std::string& path, std::size_t expected) {
  const std::vector<char> bytes =
      detail::read_file_bytes(path, "truth file (is this a simulated traversal?)", 3 * std::uint64_t{kMaxScanPoints});
  if (bytes.size() != 3 * expected) {
    throw InputError(located(path, "", "expected " + std::to_string(expected) + " records of 3 bytes (one per scan point), found " +
                                           std::to_string(bytes.size()) + " bytes"));
  }
  ScanTruth truth;
  truth.classes.resize(expected);
  truth.ids.resize(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    truth.classes[i] = static_cast<std::uint8_t>(bytes[3 * i]);
    if (truth.classes[i] > 2) {
      throw InputError(located(path, "byte " + std::to_string(3 * i), "expected a class 0, 1 or 2, found " + std::to_string(truth.classes[i])));
    }
    truth.ids[i] = static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[3 * i + 1])) |
                   static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[3 * i + 2])) << 8;
  }
  return truth;
}

std::vector<std::uint8_t> read_truth_classes(const std::string& path, std::size_t expected) {
  return read_scan_truth(path, expected).classes;
}

}  // namespace steadymap
