#pragma once
// The experiment tests' data sets: a preset.json like `simulate --preset paper` writes, with a truth
// trajectory and an empty scan list (the RobotCar layout, detect_source_format) per traversal; a
// KITTI data set written by hand; and a stand-in for the steadymap executable.
#include <sys/stat.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "steadymap/formats/core/pose.h"
#include "steadymap/formats/io/tum.h"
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
    test::write_text(dir / name / "velodyne_left.timestamps", "");
    json << (i ? "," : "") << "{\"name\": \"" << name << "\", \"day\": " << days[i] << ", \"mapping\": "
         << (mapping[i] ? "true" : "false") << "}";
  }
  json << "]}";
  test::write_text(dir / "preset.json", json.str());
  return dir;
}

// A KITTI data set as a user writes its index: sequences seq/00 (mapping, day 0) and seq/01 (day 3),
// each a velodyne/000000.bin (what detect_source_format looks for), their poses as TUM files
// poses/00.tum and poses/01.tum; 00 names its format, 01's is detected.
inline std::filesystem::path make_kitti_dataset(const std::filesystem::path& dir) {
  for (const char* name : {"00", "01"}) {
    std::filesystem::create_directories(dir / "seq" / name / "velodyne");
    std::filesystem::create_directories(dir / "poses");
    test::write_text(dir / "seq" / name / "velodyne" / "000000.bin", "");
    Trajectory poses({{1000000, to_isometry(Pose2{0, 0, 0})}, {2000000, to_isometry(Pose2{1, 0, 0})}});
    write_tum((dir / "poses" / (std::string(name) + ".tum")).string(), poses);
  }
  test::write_text(dir / "preset.json",
                   "{\"traversals\": [\n"
                   "  {\"name\": \"00\", \"day\": 0, \"mapping\": true, \"format\": \"kitti\", \"path\": \"seq/00\", \"poses\": \"poses/00.tum\"},\n"
                   "  {\"name\": \"01\", \"day\": 3, \"mapping\": false, \"path\": \"seq/01\", \"poses\": \"poses/01.tum\"}]}\n");
  return dir;
}

// Stands in for the steadymap executable: logs each call, writes the job's output (a localisation
// and an aligned ground truth: the traversal's truth, else the --poses file).
inline std::string make_fake_exe(const std::filesystem::path& dir) {
  const std::filesystem::path exe = dir / "fake_steadymap.sh";
  test::write_text(exe,
                   "#!/bin/sh\n"
                   "echo \"$1\" >> " + (dir / "calls.log").string() + "\n"
                   "cmd=$1; out=''; trav=''; poses=''\n"
                   "while [ $# -gt 0 ]; do case $1 in -o) out=$2; shift;; --traversal) trav=$2; shift;; --poses) poses=$2; shift;; esac; shift; done\n"
                   "ref=${poses:-$trav/truth/poses_velodyne.tum}\n"
                   "case $cmd in\n"
                   "  build) echo map > $out;;\n"
                   "  partition-score) echo '{\"SA\": 0.99, \"DA\": 0.95, \"AA\": 0.97, \"semi_static_recall\": 0.9}';;\n"
                   "  localize) cp $ref $out;;\n"
                   "  align-gt) cp $ref $out;;\n"
                   "esac\n");
  chmod(exe.c_str(), 0755);
  return exe.string();
}

}  // namespace steadymap::test
