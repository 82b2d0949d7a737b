#include "steadymap/converters/pose_source.h"

#include <filesystem>

#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

/// "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
std::string choices(std::initializer_list<PoseSource> allowed) {
  std::string out;
  std::size_t i = 0;
  for (PoseSource s : allowed) {
    out += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::string("'") + to_string(s) + "'";
    ++i;
  }
  return out;
}

}  // namespace

const char* to_string(PoseSource source) {
  switch (source) {
    case PoseSource::kGroundTruth: return "gt";
    case PoseSource::kTruth: return "truth";
    case PoseSource::kIns: return "ins";
    case PoseSource::kGps: return "gps";
    case PoseSource::kAuto: return "auto";
  }
  return "?";
}

PoseSource parse_pose_source(const std::string& name, std::initializer_list<PoseSource> allowed, const std::string& option) {
  for (PoseSource s : allowed) {
    if (name == to_string(s)) return s;
  }
  throw InputError(option + ": expected " + choices(allowed) + ", found " + quote_input(name));
}

PoseSource parse_pose_argument(const std::string& value, std::initializer_list<PoseSource> allowed, SourceOptions* source) {
  for (PoseSource s : allowed) {
    if (value == to_string(s)) return s;
  }
  if (!std::filesystem::is_regular_file(value)) {
    throw InputError("--poses: expected " + choices(allowed) + " (or a TUM file of a kitti or pcd source's sensor poses), found " + quote_input(value));
  }
  source->poses_tum = value;
  return PoseSource::kGroundTruth;
}

}  // namespace steadymap
