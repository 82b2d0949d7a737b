#include "steadymap/converters/truth.h"

#include <filesystem>

#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/error.h"
#include "text_reader.h"

namespace steadymap {

std::string truth_classes_path(const std::string& traversal_dir, Timestamp stamp) {
  return (std::filesystem::path(traversal_dir) / "truth/velodyne_left" / (std::to_string(stamp) + ".truth")).string();
}

std::vector<std::uint8_t> read_truth_classes(const std::string& path, std::size_t expected) {
  const std::vector<char> bytes =
      detail::read_file_bytes(path, "truth file (is this a simulated traversal?)", 3 * std::uint64_t{kMaxScanPoints});
  if (bytes.size() != 3 * expected) {
    throw InputError(located(path, "", "expected " + std::to_string(expected) + " records of 3 bytes (one per scan point), found " +
                                           std::to_string(bytes.size()) + " bytes"));
  }
  std::vector<std::uint8_t> cls(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    cls[i] = static_cast<std::uint8_t>(bytes[3 * i]);
    if (cls[i] > 2) throw InputError(located(path, "byte " + std::to_string(3 * i), "expected a class 0, 1 or 2, found " + std::to_string(cls[i])));
  }
  return cls;
}

}  // namespace steadymap
