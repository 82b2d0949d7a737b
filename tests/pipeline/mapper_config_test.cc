// The build configuration: the shipped default file, round trips, and errors naming the key.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/mapper_config.h"

namespace steadymap {
namespace {

TEST(MapperConfig, ShippedDefaultFileEqualsTheBuiltInDefaults) {
  const MapperConfig file = load_mapper_config(std::string(STEADYMAP_SOURCE_DIR) + "/pipeline/config/build_default.yaml");
  EXPECT_EQ(mapper_config_to_yaml(file), mapper_config_to_yaml(MapperConfig{}));
}

TEST(MapperConfig, YamlRoundTripKeepsEveryValue) {
  MapperConfig c;
  c.map.voxel_size = 0.4;
  c.map.tiling.size = {100, 120, 16};
  c.map.map_classes = ClassSet::parse("S,E");
  c.map.occupancy.free_lik_scale = 0.2;
  c.partition.dynamic_filter = true;
  c.partition.dynamic.tracker.moving_speed = 2.25;
  c.label_table = "my labels.yaml";
  c.deskew = false;
  const std::string text = mapper_config_to_yaml(c);
  const MapperConfig back = parse_mapper_config(text, "round-trip");
  EXPECT_EQ(mapper_config_to_yaml(back), text);
  EXPECT_DOUBLE_EQ(back.map.voxel_size, 0.4);
  EXPECT_EQ(back.map.map_classes, ClassSet::parse("S,E"));
  EXPECT_DOUBLE_EQ(back.partition.dynamic.tracker.moving_speed, 2.25);
  EXPECT_EQ(back.label_table, "my labels.yaml");
  EXPECT_FALSE(back.deskew);
  // Without threads: what archives and checkpoint fingerprints record.
  EXPECT_EQ(mapper_config_to_yaml(c, false).find("num_threads"), std::string::npos);
}

TEST(MapperConfig, OnlyTheGivenKeysChange) {
  const MapperConfig c = parse_mapper_config("tracker:\n  gate: 2.0\n", "partial.yaml");
  EXPECT_DOUBLE_EQ(c.partition.dynamic.tracker.gate, 2.0);
  EXPECT_DOUBLE_EQ(c.map.voxel_size, 0.6);
  EXPECT_EQ(c.map.num_threads, 2);
}

void expect_error(const std::string& yaml, const std::string& fragment) {
  try {
    parse_mapper_config(yaml, "bad.yaml");
    FAIL() << "no error for: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
}

TEST(MapperConfig, BadFilesNameTheKey) {
  expect_error("map:\n  voxel: 0.5\n", "map.voxel");                      // unknown key
  expect_error("map:\n  voxel_size: big\n", "map.voxel_size");            // not a number
  expect_error("map:\n  voxel_size: -1\n", "voxel_size must be in [0.01, 100] m");  // invalid value
  expect_error("map:\n  voxel_size: 1e-9\n", "voxel_size must be in [0.01, 100] m");  // cell keys would overflow
  expect_error("map:\n  submap_size: [1e308, 200, 20]\n", "tiling.size must be <= 10000 m");
  expect_error("map:\n  submap_size: [1, 2]\n", "map.submap_size");       // wrong shape
  expect_error("map:\n  classes: SX\n", "map.classes");                   // bad class set
  expect_error("tracker:\n  stop_speed: 9\n", "tracker.stop_speed");      // cross-field check
  expect_error("map: [1, 2]\n", "expected a map of keys");
  expect_error("map:\n  voxel_size: [\n", "not valid YAML");
  expect_error("map:\n  voxel_size: .nan\n", "map.voxel_size (line 2): expected a finite number, found '.nan'");
}

TEST(MapperConfig, AKeyGivenTwiceNamesBothLines) {
  expect_error("map:\n  voxel_size: 0.5\n  bundle_rays: true\n  voxel_size: 0.7\n",
               "map.voxel_size (line 4): key given twice, on lines 2 and 4");
  expect_error("map:\n  voxel_size: 0.5\nground: {}\nmap:\n  bundle_rays: true\n", "map (line 4): key given twice, on lines 1 and 4");
}

TEST(MapperConfig, CommentedDumpReadsBackToTheSameConfig) {
  const std::string defaults = dump_mapper_config_yaml(MapperConfig{});
  EXPECT_NE(defaults.find("  voxel_size: 0.6                   # cell edge (paper: 0.6) [m]\n"), std::string::npos) << defaults;
  const MapperConfig back = parse_mapper_config(defaults, "dump");
  EXPECT_EQ(mapper_config_to_yaml(back), mapper_config_to_yaml(MapperConfig{}));
  EXPECT_EQ(dump_mapper_config_yaml(back), defaults);
  MapperConfig c;
  c.map.voxel_size = 0.4;
  c.label_table = "my # labels.yaml";
  c.partition.dynamic.tracker.moving_speed = 2.25;
  const MapperConfig changed = parse_mapper_config(dump_mapper_config_yaml(c), "dump");
  EXPECT_EQ(mapper_config_to_yaml(changed), mapper_config_to_yaml(c));
  EXPECT_NE(dump_mapper_config_yaml(changed), defaults);
}

}  // namespace
}  // namespace steadymap
