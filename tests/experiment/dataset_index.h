#pragma once
// The experiment tests' data set: a preset.json like `simulate --preset paper` writes, with a truth
// trajectory per traversal and nothing else.
#include <filesystem>
#include <sstream>
#include <string>

#include "steadymap/formats/pose.h"
#include "steadymap/formats/tum.h"
#include "test_util.h"

namespace steadymap::test {

// A data set index like `simulate --preset paper` writes: 9 traversals over 7 days, two on the first
// and the last day; the first traversal of those days is a mapping traversal.
inline std::filesystem::path make_dataset(const std::filesystem::path& dir, int days_with_two_traversals_first_and_last = 7) {
  const int days[] = {0, 0, 1, 2, 4, 5, 6, 8, 8};
  const bool mapping[] = {true, false, false, false, false, false, false, true, false};
  std::ostringstream json;
  json << "{\"preset\": \"paper\", \"traversals\": [";
  for (int i = 0; i < 9 && i < days_with_two_traversals_first_and_last + 2; ++i) {
    const std::string name = "trav" + std::to_string(i);
    std::filesystem::create_directories(dir / name / "truth");
    Trajectory gt({{1000000, to_isometry(Pose2{0, 0, 0})}, {2000000, to_isometry(Pose2{1, 0, 0})}});
    write_tum((dir / name / "truth" / "poses_velodyne.tum").string(), gt);
    json << (i ? "," : "") << "{\"name\": \"" << name << "\", \"day\": " << days[i] << ", \"mapping\": "
         << (mapping[i] ? "true" : "false") << "}";
  }
  json << "]}";
  test::write_text(dir / "preset.json", json.str());
  return dir;
}

}  // namespace steadymap::test
