// `steadymap merge` (map_merge.h): maps that cannot be merged are refused with the reason and leave
// no output; the merged archive holds every submap of every input, fused cells and the provenance of
// each input.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/pipeline/map_merge.h"
#include "steadymap/pipeline/mapper_config.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

NdtCell cell_of(std::uint32_t n, float log_odds, double mean_x) {
  NdtCell c;
  c.n = n;
  c.log_odds = log_odds;
  c.set_mean({mean_x, 0.0, 0.0});
  c.set_scatter(Eigen::Matrix3d::Identity() * 0.01 * n);
  c.class_points = {n, 0, 0};
  return c;
}

/// A map of traversal `name` with one cell in each of `tiles` (cell (100·a + 1, 100·b + 1, 0), inside tile (a, b, 0)).
NdtMap small_map(const std::string& name, const std::vector<int>& tiles, std::uint32_t n = 4) {
  NdtMap m;
  m.metadata.georeference.utm_zone = "30U";
  m.metadata.georeference.origin_ned = {5735848.0, 620057.0, -114.0};
  m.metadata.sources = {{name, 1000, 2000}};
  m.metadata.extra["command_line"] = "steadymap build --traversal " + name;
  m.metadata.extra["mapper_config"] = mapper_config_to_yaml(MapperConfig{}, false);
  for (int a : tiles) {
    Submap s;
    s.key = {a, 0, 0};
    s.keys = {{a * 334 + 1, 1, 0}};  // 334 cells of 0.6 m: the next tile's first cells
    s.cells = {cell_of(n, 2.0f, 0.1 * a)};
    m.submaps.push_back(s);
  }
  return m;
}

std::string write(const fs::path& dir, const std::string& file, const NdtMap& m) {
  const std::string path = (dir / file).string();
  write_map(path, m);
  return path;
}

/// The message of the InputError merge_maps throws; fails the test when it succeeds or writes the output.
std::string refusal(const std::vector<std::string>& inputs, const fs::path& output) {
  const bool existed = fs::exists(output);
  try {
    merge_maps({inputs, output.string(), "steadymap merge"});
  } catch (const InputError& e) {
    EXPECT_EQ(fs::exists(output), existed) << output;
    return e.what();
  }
  ADD_FAILURE() << "merged, expected a refusal";
  return "";
}

TEST(MapMergeJob, MapsOfAnotherLatticeFrameClassSetOrBuilderAreRefusedWithTheReason) {
  const fs::path dir = test::scratch_dir("map_merge_refusals");
  const std::string a = write(dir, "a.h5", small_map("t1", {0}));
  struct Case {
    const char* what;
    std::function<void(NdtMap*)> change;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"voxel", [](NdtMap* m) { m->metadata.voxel_size = 0.5; }, "/parameters@voxel_size: cannot be merged with"},
      {"tiling", [](NdtMap* m) { m->metadata.tiling.size = {100, 100, 20}; }, "submap size"},
      {"frame", [](NdtMap* m) { m->metadata.georeference.origin_ned.x() += 5.0; }, "different world frames"},
      {"zone", [](NdtMap* m) { m->metadata.georeference.utm_zone = "31U"; }, "UTM zone '30U' in A, '31U' in B"},
      {"classes", [](NdtMap* m) { m->metadata.map_classes = ClassSet::static_only(); }, "map classes S,E,D in A, S in B"},
      {"occupancy", [](NdtMap* m) { m->metadata.occupancy.hit_log_odds = 0.85; }, "occupancy constants differ"},
      {"builder",
       [](NdtMap* m) {
         MapperConfig c;
         c.map.carve_with_all_rays = false;
         m->metadata.extra["mapper_config"] = mapper_config_to_yaml(c, false);
       },
       "carve_with_all_rays true"},
      {"twice", [](NdtMap* m) { m->metadata.sources.front().name = "t1"; }, "both hold traversal t1 (its points would count twice)"},
  };
  for (const Case& c : cases) {
    NdtMap b = small_map("t2", {0});
    c.change(&b);
    const std::string path_b = write(dir, std::string("b_") + c.what + ".h5", b);
    const std::string message = refusal({a, path_b}, dir / "m.h5");
    EXPECT_NE(message.find(c.message), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(path_b), std::string::npos) << c.what << ": names the input: " << message;
  }
  EXPECT_NE(refusal({a, a}, dir / "a.h5").find("is the same file as the input"), std::string::npos);
}

TEST(MapMergeJob, AFormat1MapIsRefusedBesideAFormat2Map) {
  const fs::path dir = test::scratch_dir("map_merge_format");
  const std::string v1 = std::string(STEADYMAP_SOURCE_DIR) + "/tests/formats/data/sample_v1.h5";
  NdtMap v2 = read_map(v1);  // the same lattice, frame and classes, written as format 2
  v2.metadata.sources = {{"other", 1, 2}};
  v2.metadata.extra.erase("mapper_config");
  const std::string path = write(dir, "v2.h5", v2);
  const std::string message = refusal({v1, path}, dir / "m.h5");
  EXPECT_NE(message.find("archive format 1.0 in A, 2.1 in B"), std::string::npos) << message;
}

TEST(MapMergeJob, TheMergedMapHoldsEverySubmapTheFusedCellsAndEachInputsProvenance) {
  const fs::path dir = test::scratch_dir("map_merge_provenance");
  const std::string a = write(dir, "a.h5", small_map("t1", {0, 1}, 4));
  const std::string b = write(dir, "b.h5", small_map("t2", {1, 2}, 6));
  const fs::path out = dir / "m.h5";
  const MergeSummary s = merge_maps({{a, b}, out.string(), "steadymap merge a.h5 b.h5 -o m.h5"});
  EXPECT_EQ(s.submaps, 3u);
  EXPECT_EQ(s.cells, 3u);
  EXPECT_EQ(s.cells_in, 4u);
  EXPECT_TRUE(test::no_temporary_files(dir));
  const NdtMap m = read_map(out.string());
  ASSERT_EQ(m.submaps.size(), 3u);
  const NdtCell& fused = m.submaps[1].cells.at(0);  // tile (1, 0, 0): 4 points of t1, 6 of t2
  EXPECT_EQ(fused.n, 10u);
  EXPECT_EQ(fused.class_points, (std::array<std::uint32_t, 3>{10, 0, 0}));
  EXPECT_FLOAT_EQ(fused.log_odds, 4.0f);
  EXPECT_FLOAT_EQ(fused.mean[0], 0.1f);
  ASSERT_EQ(m.metadata.sources.size(), 2u);
  EXPECT_EQ(m.metadata.sources[0].name, "t1");
  EXPECT_EQ(m.metadata.sources[1].name, "t2");
  const auto& extra = m.metadata.extra;
  EXPECT_EQ(extra.at("created_by"), "steadymap merge");
  EXPECT_EQ(extra.at("command_line"), "steadymap merge a.h5 b.h5 -o m.h5");
  EXPECT_EQ(extra.at("input_00.command_line"), "steadymap build --traversal t1");
  EXPECT_EQ(extra.at("input_01.command_line"), "steadymap build --traversal t2");
  EXPECT_EQ(extra.at("mapper_config"), mapper_config_to_yaml(MapperConfig{}, false));
  EXPECT_EQ(extra.count("input_01.mapper_config"), 0u);  // the same as the merged map's
  EXPECT_NE(extra.at("merged_inputs").find("input_01: " + b + " (traversals t2; 2 cells"), std::string::npos) << extra.at("merged_inputs");
  // A merged map merges again: its provenance nests.
  const std::string c = write(dir, "c.h5", small_map("t3", {5}));
  merge_maps({{out.string(), c}, (dir / "m2.h5").string(), "steadymap merge"});
  const NdtMap m2 = read_map((dir / "m2.h5").string());
  EXPECT_EQ(m2.metadata.sources.size(), 3u);
  EXPECT_EQ(m2.metadata.extra.at("input_00.input_01.command_line"), "steadymap build --traversal t2");
}

}  // namespace
}  // namespace steadymap
