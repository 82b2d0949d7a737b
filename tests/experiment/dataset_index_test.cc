// The data set index (preset.json) with the keys a user writes for KITTI and PCD sequences: read,
// and refused entry by entry naming the file, the entry and the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "steadymap/experiment/dataset_index.h"
#include "steadymap/formats/core/error.h"
#include "dataset_index.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

TEST(ExperimentDatasetIndex, FormatPathPosesAndOdometryOfKittiAndPcdEntriesAreRead) {
  const fs::path dir = test::make_kitti_dataset(test::scratch_dir("dataset_index_read") / "data");
  fs::create_directories(dir / "scans" / "pcd");
  test::write_text(dir / "scans" / "pcd" / "000000.pcd", "");
  test::write_text(dir / "odo.tum", "");
  test::write_text(dir / "preset.json",
                   "{\"traversals\": [\n"
                   "  {\"name\": \"00\", \"day\": 0, \"mapping\": true, \"format\": \"kitti\", \"path\": \"seq/00\", \"poses\": \"poses/00.tum\"},\n"
                   "  {\"name\": \"01\", \"day\": 3, \"mapping\": false, \"path\": \"seq/01\"},\n"
                   "  {\"name\": \"scans\", \"day\": 5, \"mapping\": false, \"poses\": \"poses/01.tum\", \"odometry\": \"odo.tum\", \"scans\": 1}]}\n");
  const std::vector<TraversalEntry> t = read_dataset_index(dir.string());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].name, "00");
  EXPECT_EQ(t[0].path, (dir / "seq" / "00").string());
  EXPECT_EQ(t[0].format, "kitti");
  EXPECT_TRUE(t[0].format_given);
  EXPECT_EQ(t[0].poses, (dir / "poses" / "00.tum").string());
  EXPECT_TRUE(t[0].mapping);
  EXPECT_EQ(t[0].truth, "");
  EXPECT_EQ(t[1].format, "kitti");  // detected: velodyne/*.bin
  EXPECT_FALSE(t[1].format_given);
  EXPECT_EQ(t[1].poses, "");        // its own poses.txt
  EXPECT_EQ(t[1].day, 3);
  EXPECT_EQ(t[2].path, (dir / "scans").string());  // path defaults to the name
  EXPECT_EQ(t[2].format, "pcd");                    // detected: pcd/*.pcd
  EXPECT_EQ(t[2].odometry, (dir / "odo.tum").string());
  EXPECT_FALSE(t[2].mapping);
}

TEST(ExperimentDatasetIndex, SimulatedTraversalsAreRobotCarWithTheirTruth) {
  const fs::path dir = test::make_dataset(test::scratch_dir("dataset_index_sim") / "data", 1);
  const std::vector<TraversalEntry> t = read_dataset_index(dir.string());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].path, (dir / "trav1").string());
  EXPECT_EQ(t[1].format, "robotcar");
  EXPECT_FALSE(t[1].format_given);
  EXPECT_EQ(t[1].truth, (dir / "trav1" / "truth" / "poses_velodyne.tum").string());
}

/// The message read_dataset_index refuses `entry` with (the second entry; the first is a good one).
std::string refusal(const fs::path& dir, const std::string& entry) {
  test::write_text(dir / "preset.json", "{\"traversals\": [{\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\"}, " + entry + "]}");
  try {
    read_dataset_index(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ExperimentDatasetIndex, BadEntriesAreRefusedNamingTheFileTheEntryAndTheReason) {
  const fs::path dir = test::make_kitti_dataset(test::scratch_dir("dataset_index_bad") / "data");
  const std::string at = (dir / "preset.json").string() + ": traversals[1]: ";
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/01", "format": "velodyne"})"),
            at + "format: expected robotcar, kitti, pcd or mcap, found 'velodyne'");
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/01", "poses": "poses/07.tum"})"),
            at + "poses: expected a file, found none at " + (dir / "poses" / "07.tum").string());
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": "yes", "path": "seq/01"})"),
            at + "mapping: expected true or false, found string '\"yes\"'");
  // and the rest of what an entry can get wrong
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/01", "odometry": "odo.tum"})"),
            at + "odometry: expected a file, found none at " + (dir / "odo.tum").string());
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "path": "seq/01"})"), at + "expected the key 'mapping' (required: name, day, mapping)");
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 1.5, "mapping": false, "path": "seq/01"})"),
            at + "day: expected a whole number of days in [-1000000, 1000000], found number '1.5'");
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 9000000000, "mapping": false, "path": "seq/01"})"),
            at + "day: expected a whole number of days in [-1000000, 1000000], found number '9000000000'");
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/09"})"),
            at + "'01': no folder (or bag) " + (dir / "seq" / "09").string());
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/01", "format": 3})"),
            at + "format: expected a non-empty string, found number '3'");
  fs::create_directories(dir / "empty");
  EXPECT_NE(refusal(dir, R"({"name": "empty", "day": 3, "mapping": false})").find(at + "no \"format\" given and none detected: "), std::string::npos);
  fs::create_directories(dir / "drive" / "gps");  // a RobotCar layout
  EXPECT_EQ(refusal(dir, R"({"name": "drive", "day": 3, "mapping": false})"),
            at + "'drive' is robotcar, '00' kitti: a data set is one world frame, that of the first RobotCar traversal's INS or that of "
                 "the KITTI/PCD poses; put them in separate data sets");
  EXPECT_NE(refusal(dir, R"({"name": "drive", "day": 3, "mapping": false, "poses": "poses/01.tum"})").find(at + "poses and odometry are for kitti and pcd"),
            std::string::npos);
  EXPECT_EQ(refusal(dir, R"({"name": "01", "day": 3, "mapping": false, "path": "seq/01"})"), "(accepted)");
}

// Names become parts of output paths and job ids: one path component each.
TEST(ExperimentDatasetIndex, NamesThatWouldLeaveTheOutputFolderAreRefused) {
  const fs::path dir = test::make_kitti_dataset(test::scratch_dir("dataset_index_names") / "data");
  const std::string at = (dir / "preset.json").string() + ": traversals[1].name: the name ";
  const std::string rule = "; names are used as one file or folder name inside the output folder";
  EXPECT_EQ(refusal(dir, R"({"name": "../../../X", "day": 3, "mapping": false, "path": "seq/01"})"),
            at + "'../../../X' holds a path separator" + rule);
  EXPECT_EQ(refusal(dir, R"({"name": "seq/01", "day": 3, "mapping": false})"), at + "'seq/01' holds a path separator" + rule);
  EXPECT_EQ(refusal(dir, R"({"name": "..", "day": 3, "mapping": false, "path": "seq/01"})"), at + "'..' is a relative folder reference" + rule);
  EXPECT_EQ(refusal(dir, R"({"name": "a\tb", "day": 3, "mapping": false, "path": "seq/01"})"), at + "'a\\x09b' holds a control byte" + rule);
}

TEST(ExperimentDatasetIndex, KeysGivenTwiceAreRefusedNamingTheKeyAndBothLines) {
  const fs::path dir = test::make_kitti_dataset(test::scratch_dir("dataset_index_twice") / "data");
  const std::string index = (dir / "preset.json").string();
  auto error_of = [&](const std::string& json) {
    test::write_text(dir / "preset.json", json);
    try {
      read_dataset_index(dir.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error_of("{\"traversals\": [\n"
                     "  {\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\"},\n"
                     "  {\"name\": \"01\", \"day\": 3,\n"
                     "   \"mapping\": false, \"path\": \"seq/01\", \"day\": 4}]}\n"),
            index + ": traversals[1].day (line 4): key given twice, on lines 3 and 4");
  EXPECT_EQ(error_of("{\"traversals\": [{\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\"}],\n"
                     " \"traversals\": []}\n"),
            index + ": traversals (line 2): key given twice, on lines 1 and 2");
  EXPECT_EQ(error_of("{\"traversals\": [{\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\", \"extra\": {\"a\": [1, {\"b\": 1, \"b\": 2}]}}]}"),
            index + ": traversals[0].extra.a[1].b (line 1): key given twice, on lines 1 and 1");
  // The same key in two objects is no repetition.
  EXPECT_EQ(error_of("{\"traversals\": [{\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\"},"
                     "{\"name\": \"01\", \"day\": 3, \"mapping\": false, \"path\": \"seq/01\"}]}"),
            "(accepted)");
}

}  // namespace
}  // namespace steadymap
