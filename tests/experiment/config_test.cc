// The experiment's settings file: the commented dump read back, keys given twice, bad values.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "steadymap/experiment/config.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

std::string error_of(const fs::path& file, const std::string& yaml) {
  test::write_text(file, yaml);
  try {
    read_experiment_config(file.string(), false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExperimentConfig, CommentedDumpReadsBackToTheSameSettings) {
  const fs::path dir = test::scratch_dir("experiment_config_dump");
  const std::string defaults = dump_experiment_config_yaml(ExperimentConfig{});
  EXPECT_NE(defaults.find("\nmethods: [baseline, filtered, static, combined]"), std::string::npos) << defaults;
  test::write_text(dir / "defaults.yaml", defaults);
  EXPECT_EQ(dump_experiment_config_yaml(read_experiment_config((dir / "defaults.yaml").string(), false)), defaults);

  ExperimentConfig c;
  c.data_dir = (dir / "data").string();
  c.methods = {"static"};
  c.particles = 10;
  c.seed = 3;
  c.build_args = {"--voxel", "1.0"};
  const std::string text = dump_experiment_config_yaml(c);
  test::write_text(dir / "changed.yaml", text);
  const ExperimentConfig back = read_experiment_config((dir / "changed.yaml").string());
  EXPECT_EQ(dump_experiment_config_yaml(back), text);
  EXPECT_EQ(back.data_dir, c.data_dir);
  EXPECT_EQ(back.build_args, c.build_args);
  EXPECT_EQ(back.particles, 10);
}

TEST(ExperimentConfig, BadFilesNameTheKeyAndTheLine) {
  const fs::path file = test::scratch_dir("experiment_config_errors") / "exp.yaml";
  const std::string f = file.string();
  EXPECT_EQ(error_of(file, "seed: 1\nparticles: 5\nseed: 2\n"), f + ": seed (line 3): key given twice, on lines 1 and 3");
  EXPECT_EQ(error_of(file, "particels: 3\n"),
            f + ": particels (line 1): unknown key (known: data_dir, map_types, methods, mapping_traversals, particles, seed, threads_per_job, "
                "build_args, localize_args, localizers, cluster)");
  EXPECT_EQ(error_of(file, "particles: many\n"), f + ": particles (line 1): expected an integer, found 'many'");
  EXPECT_EQ(error_of(file, "particles: 0\n"), f + ": particles (line 1): expected a value in [1, 1000000], found 0");
  EXPECT_EQ(error_of(file, "map_types: [static, nosuchmap]\n"), f + ": map_types (line 1): expected baseline or static, found 'nosuchmap'");
}

TEST(ExperimentConfig, ClusterTimeIsAWallTimeInAFormSlurmAccepts) {
  const fs::path file = test::scratch_dir("experiment_config_time") / "exp.yaml";
  for (const char* good : {"04:00:00", "1-00:00:00", "90", "0", "1:30", "100:00:00", "2-12", "2-12:30", "365-00:00:00", "525600"}) {
    EXPECT_EQ(error_of(file, std::string("cluster:\n  time: \"") + good + "\"\n"), "no error") << good;
  }
  const std::string rule = "expected a wall time [D-]HH:MM:SS, D-HH[:MM], MM:SS or minutes (minutes and seconds below 60, hours below 24 "
                           "after days, at most 365 days), such as 04:00:00, 1-00:00:00 or 90, found ";
  EXPECT_EQ(error_of(file, "cluster:\n  time: 99:99:99\n"), file.string() + ": cluster.time (line 2): " + rule + "'99:99:99'");
  for (const char* bad : {"10:60:00", "1:60", "1-24:00:00", "1-1:555", "366-00:00:00", "525601", "1:2:3:4", "1--1", "", "4h", "12345678"}) {
    EXPECT_NE(error_of(file, std::string("cluster:\n  time: \"") + bad + "\"\n").find("cluster.time (line 2): " + rule), std::string::npos)
        << bad;
  }
  ClusterRunConfig c;
  c.time = "99:99:99";
  EXPECT_EQ(c.validate(), "cluster.time: " + rule + "'99:99:99'");
}

}  // namespace
}  // namespace steadymap
