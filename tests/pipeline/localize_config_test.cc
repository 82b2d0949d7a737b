// The --config file of `steadymap localize`: the localizer keys over the defaults, errors naming
// the key and its line, the commented dump read back.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/mapper_config.h"

namespace steadymap {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_localize_config(yaml, "loc.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LocalizeConfig, ReadsNestedKeysOverTheDefaults) {
  const LocalizeConfig c = parse_localize_config(
      "localizer:\n  num_particles: 250\n  motion:\n    x: {trans_coeff: 0.2}\n  measurement:\n    model: loglik\n"
      "tracker:\n  gate: 2.0\n",
      "loc.yaml");
  EXPECT_EQ(c.mcl.num_particles, 250u);
  EXPECT_DOUBLE_EQ(c.mcl.motion.x.trans_coeff, 0.2);
  EXPECT_DOUBLE_EQ(c.mcl.motion.x.yaw_coeff, 0.05);
  EXPECT_EQ(c.mcl.measurement.model, ScoreModel::kNormalizedLogLik);
  EXPECT_EQ(c.mcl.search_particles, 5000u);
  EXPECT_DOUBLE_EQ(c.scans.partition.dynamic.tracker.gate, 2.0);
}

TEST(LocalizeConfig, BadFilesNameTheKeyAndTheLine) {
  EXPECT_EQ(error_of("localizer:\n  num_particle: 3\n"), "loc.yaml: localizer.num_particle (line 2): unknown key");
  EXPECT_EQ(error_of("localizer:\n  measurement:\n    model: fast\n"),
            "loc.yaml: localizer.measurement.model (line 3): expected d2d or loglik, found 'fast'");
  EXPECT_EQ(error_of("localizer:\n  map:\n    load_radius: .inf\n"),
            "loc.yaml: localizer.map.load_radius (line 3): expected a finite number, found '.inf'");
  EXPECT_EQ(error_of("localizer:\n  seed: one\n"), "loc.yaml: localizer.seed (line 2): expected a non-negative integer, found 'one'");
}

TEST(LocalizeConfig, AKeyGivenTwiceNamesBothLines) {
  EXPECT_EQ(error_of("localizer:\n  seed: 1\n  motion: {gap_translation: 5}\n  seed: 2\n"),
            "loc.yaml: localizer.seed (line 4): key given twice, on lines 2 and 4");
  EXPECT_EQ(error_of("localizer:\n  seed: 1\nlocalizer:\n  seed: 2\n"), "loc.yaml: localizer (line 3): key given twice, on lines 1 and 3");
  // The sections of how scans are prepared too.
  EXPECT_EQ(error_of("tracker:\n  gate: 2\n  gate: 3\n"), "loc.yaml: tracker.gate (line 3): key given twice, on lines 2 and 3");
}

TEST(LocalizeConfig, CommentedDumpReadsBackToTheSameConfig) {
  const std::string defaults = dump_localize_config_yaml(LocalizeConfig{});
  EXPECT_NE(defaults.find("\nlocalizer:"), std::string::npos) << defaults;
  EXPECT_NE(defaults.find("    model: d2d"), std::string::npos) << defaults;
  EXPECT_EQ(dump_localize_config_yaml(parse_localize_config(defaults, "dump")), defaults);
  LocalizeConfig c = parse_localize_config("localizer:\n  measurement: {neighbours: faces}\n  seed: 7\ntracker:\n  gate: 2.0\n", "loc.yaml");
  const std::string text = dump_localize_config_yaml(c);
  const LocalizeConfig back = parse_localize_config(text, "dump");
  EXPECT_EQ(dump_localize_config_yaml(back), text);
  EXPECT_EQ(back.mcl.measurement.neighbours, MapNeighbours::kFaces);
  EXPECT_EQ(back.mcl.seed, 7u);
  EXPECT_DOUBLE_EQ(back.scans.partition.dynamic.tracker.gate, 2.0);
  EXPECT_NE(text, defaults);
}

}  // namespace
}  // namespace steadymap
