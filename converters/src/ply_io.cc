// Reads the PLY of write_ply (point_cloud.cc): binary little-endian, one vertex element with float
// x, y, z, intensity.
#include <cstring>
#include <sstream>

#include "steadymap/converters/point_cloud.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

namespace steadymap {
namespace {

const char* const kPlyProperties =
    "property float x\nproperty float y\nproperty float z\nproperty float intensity\nend_header\n";

}  // namespace

PointCloud read_ply(const std::string& path) {
  const std::vector<char> bytes = detail::read_file_bytes(path, "PLY file");
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t end = text.find("end_header\n");
  if (end == std::string::npos)
    throw InputError(located(path, "header", "expected a PLY header ending in 'end_header', found none"));
  const std::size_t body = end + std::strlen("end_header\n");
  std::istringstream header(text.substr(0, body));
  std::string line, expected_tail = kPlyProperties, tail;
  std::size_t n = 0;
  bool have_count = false;
  std::getline(header, line);
  const bool magic = line == "ply" && std::getline(header, line) && line == "format binary_little_endian 1.0";
  while (magic && std::getline(header, line)) {
    if (line.rfind("comment", 0) == 0) continue;
    if (line.rfind("element vertex ", 0) == 0) {
      std::int64_t count = 0;
      have_count = detail::parse_int64(line.substr(15), &count) && count >= 0;
      n = static_cast<std::size_t>(count);
      continue;
    }
    tail += line + "\n";
  }
  if (!magic || !have_count || tail != expected_tail || bytes.size() - body != 16 * n) {
    throw InputError(located(path, "header",
                             "expected a binary little-endian PLY with float x y z intensity and " +
                                 std::to_string(16 * n) + " bytes of vertices, found " +
                                 std::to_string(bytes.size() - body) + " bytes"));
  }
  PointCloud cloud;
  cloud.points.resize(n);
  cloud.intensity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(cloud.points[i].data(), bytes.data() + body + 16 * i, 12);
    std::memcpy(&cloud.intensity[i], bytes.data() + body + 16 * i + 12, 4);
  }
  return cloud;
}

}  // namespace steadymap
