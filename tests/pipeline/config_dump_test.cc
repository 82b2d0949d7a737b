// `config dump`: the printed defaults are valid --config files that read back to what was printed.
#include <fstream>

#include <gtest/gtest.h>

#include "steadymap/pipeline/config_dump.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/mapper_config.h"
#include "test_util.h"

namespace steadymap {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = (test::scratch_dir("config_dump") / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ConfigDump, BuildDefaultsReadBackToTheBuiltInDefaults) {
  const MapperConfig back = load_mapper_config(write("build.yaml", build_config_defaults_yaml()));
  EXPECT_EQ(mapper_config_to_yaml(back), mapper_config_to_yaml(MapperConfig{}));
  EXPECT_NE(build_config_defaults_yaml().find("# "), std::string::npos);
}

TEST(ConfigDump, LocalizeDumpReadsBackToTheSameValues) {
  NdtMclConfig c;  // non-defaults in every section, so a key read into the wrong field shows
  c.num_particles = 321;
  c.seed = 99;
  c.motion.yaw.offset = 0.0125;
  c.motion.gap_translation = 7.5;
  c.measurement.model = ScoreModel::kNormalizedLogLik;
  c.measurement.neighbours = MapNeighbours::kFaces;
  c.measurement.d2 = 0.075;
  c.measurement.max_scan_cells = 99;
  c.resampling.ess_fraction = 0.375;
  c.roughening.enabled = false;
  c.roughening.yaw_max = 0.2;
  c.status.recovery_yaw_initial = 0.5;
  c.status.lost_after_bad_updates = 17;
  c.refinement.scan_merge_factor = 3;
  c.refinement.shift_particles = false;
  c.map.coarse_factor = 2;
  const std::string text = localize_config_to_commented_yaml(c);
  const LocalizeConfig back = load_localize_config(write("localize.yaml", text));
  EXPECT_EQ(localize_config_to_commented_yaml(back.mcl), text);
  EXPECT_EQ(back.mcl.num_particles, 321u);
  EXPECT_EQ(back.mcl.measurement.model, ScoreModel::kNormalizedLogLik);
  EXPECT_EQ(back.mcl.refinement.scan_merge_factor, 3);
  EXPECT_EQ(back.mcl.map.coarse_factor, 2);
  // The defaults read back to the defaults.
  const std::string defaults = localize_config_to_commented_yaml();
  EXPECT_EQ(localize_config_to_commented_yaml(load_localize_config(write("defaults.yaml", defaults)).mcl), defaults);
}

}  // namespace
}  // namespace steadymap
