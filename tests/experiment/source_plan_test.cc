// The experiment's plan per source: a KITTI data set (no partition scores, --format and --poses on
// every job, references from align-gt) and a simulated one, whose command lines stay those of the
// plan before sources (literal argv of main's code path).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/plan_checks.h"
#include "steadymap/experiment/report.h"
#include "steadymap/experiment/runner.h"
#include "dataset_index.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;
using Argv = std::vector<std::string>;

const ExperimentJob& job_named(const ExperimentPlan& plan, const std::string& id) {
  for (const ExperimentJob& job : plan.jobs) {
    if (job.id == id) return job;
  }
  throw std::runtime_error("no job " + id);
}

TEST(ExperimentSources, KittiPlanPassesTheFormatAndPosesAndTakesItsReferencesFromAlignGt) {
  const fs::path dir = test::scratch_dir("experiment_kitti_plan");
  const std::string data = test::make_kitti_dataset(dir / "data").string(), out = (dir / "out").string();
  ExperimentConfig config;
  config.data_dir = data;
  config.methods = {"baseline", "combined"};
  const ExperimentPlan plan = make_plan(config, out);
  refuse_degenerate_plan(config, plan);
  int maps = 0, scores = 0, gts = 0, runs = 0;
  for (const ExperimentJob& job : plan.jobs) {
    maps += job.kind == JobKind::kMap;
    scores += job.kind == JobKind::kScore && job.argv[0] == "partition-score";
    gts += job.kind == JobKind::kScore && job.argv[0] == "align-gt";
    runs += job.kind == JobKind::kRun;
    EXPECT_EQ(job.source_format, "kitti") << job.id;
  }
  EXPECT_EQ(maps, 2);
  EXPECT_EQ(scores, 0) << "partition-score needs the simulator's truth";
  EXPECT_EQ(gts, 1);
  EXPECT_EQ(runs, 2 * 2);
  // Maps in the poses' frame (no --world-from); the format the index names, the poses it gives.
  EXPECT_EQ(job_named(plan, "map_data_00_static").argv,
            (Argv{"build", "--traversal", data + "/seq/00", "--format", "kitti", "--poses", data + "/poses/00.tum", "--map-type", "static", "-o",
                  out + "/data/maps/00_static.h5"}));
  const ExperimentJob& gt = job_named(plan, "gt_data_01");
  EXPECT_EQ(gt.argv, (Argv{"align-gt", "--traversal", data + "/seq/01", "--format", "kitti", "--poses", data + "/poses/01.tum", "-o",
                           out + "/data/gt/01.tum"}));
  // A detected format is passed too; the derived odometry's noise has the run's seed.
  const ExperimentJob& run = job_named(plan, "run_001");
  EXPECT_EQ(run.argv, (Argv{"localize", "--map", out + "/data/maps/00_baseline.h5", "--traversal", data + "/seq/01", "--format", "kitti", "--poses",
                            data + "/poses/01.tum", "--odometry-seed", "1", "--method", "combined", "--seed", "1", "-o",
                            out + "/runs/run_001/estimate.tum", "--particles", "500"}));
  EXPECT_EQ(run.reference_gt, gt.output);
  EXPECT_EQ(run.reference, gt.output) << "no simulator truth: both references are the source's poses from align-gt";
  EXPECT_EQ(run.poses, data + "/poses/01.tum");
  EXPECT_EQ(run.days_between, 3);
}

TEST(ExperimentSources, OdometryFromTheIndexReplacesTheDerivedOne) {
  const fs::path dir = test::scratch_dir("experiment_kitti_odometry");
  const std::string data = test::make_kitti_dataset(dir / "data").string();
  test::write_text(dir / "data" / "odo.tum", "");
  test::write_text(dir / "data" / "preset.json",
                   "{\"traversals\": [{\"name\": \"00\", \"day\": 0, \"mapping\": true, \"path\": \"seq/00\"},"
                   " {\"name\": \"01\", \"day\": 1, \"mapping\": false, \"path\": \"seq/01\", \"odometry\": \"odo.tum\"}]}");
  ExperimentConfig config;
  config.data_dir = data;
  config.map_types = {"baseline"};
  config.methods = {"baseline"};
  config.seed = 7;
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  EXPECT_EQ(job_named(plan, "map_data_00_baseline").argv[4], "kitti");
  const ExperimentJob& run = job_named(plan, "run_000");
  EXPECT_EQ(Argv(run.argv.begin() + 5, run.argv.begin() + 13),
            (Argv{"--format", "kitti", "--odometry", data + "/odo.tum", "--method", "baseline", "--seed", "7"}));
  EXPECT_EQ(run.odometry, data + "/odo.tum");
}

// The simulated data set's plan, as main's code path made it before the data set index knew sources.
TEST(ExperimentSources, SimulatedPlanKeepsItsCommandLines) {
  const fs::path dir = test::scratch_dir("experiment_sim_plan");
  const std::string data = test::make_dataset(dir / "data").string(), out = (dir / "out").string();
  ExperimentConfig config;
  config.data_dir = data;
  const ExperimentPlan plan = make_plan(config, out);
  ASSERT_EQ(plan.jobs.size(), 4u + 14u + 112u);
  EXPECT_EQ(plan.jobs[0].argv, (Argv{"build", "--traversal", data + "/trav0", "--world-from", data + "/trav0", "--map-type", "baseline", "-o",
                                     out + "/data/maps/trav0_baseline.h5"}));
  EXPECT_EQ(plan.jobs[4].argv, (Argv{"partition-score", "--traversal", data + "/trav1", "--json"}));
  EXPECT_EQ(plan.jobs[11].argv, (Argv{"align-gt", "--traversal", data + "/trav1", "--reference-traversal", data + "/trav0", "-o", out + "/data/gt/trav1.tum"}));
  EXPECT_EQ(plan.jobs[19].id, "run_001");
  EXPECT_EQ(plan.jobs[19].argv, (Argv{"localize", "--map", out + "/data/maps/trav0_baseline.h5", "--traversal", data + "/trav2", "--method", "baseline",
                                      "--seed", "1001", "-o", out + "/runs/run_001/estimate.tum", "--particles", "500"}));
  EXPECT_EQ(plan.jobs[19].reference, data + "/trav2/truth/poses_velodyne.tum");
  EXPECT_EQ(plan.jobs[19].reference_gt, out + "/data/gt/trav2.tum");
  // Their fingerprints name no source: the results of today's presets are reused, not re-run.
  EXPECT_EQ(job_fingerprint(plan.jobs[19]).find("\"source\""), std::string::npos);
}

// A RobotCar drive without the simulator's truth (a real one): no partition score, its ground truth
// is its reference; the other traversals keep theirs.
TEST(ExperimentSources, RobotCarTraversalWithoutTruthIsScoredAgainstItsGroundTruth) {
  const fs::path dir = test::scratch_dir("experiment_real_drive");
  const std::string data = test::make_dataset(dir / "data", 1).string();
  fs::remove_all(dir / "data" / "trav1" / "truth");
  ExperimentConfig config;
  config.data_dir = data;
  config.map_types = {"baseline"};
  config.methods = {"baseline"};
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  ASSERT_EQ(plan.jobs.size(), 1u + 1u + 2u + 2u);  // a map, trav2's score, two ground truths, two runs
  EXPECT_EQ(plan.jobs[1].id, "score_data_trav2");
  EXPECT_EQ(job_named(plan, "run_000").reference, job_named(plan, "run_000").reference_gt);
  EXPECT_EQ(job_named(plan, "run_000").reference_gt, (dir / "out" / "data" / "gt" / "trav1.tum").string());
  EXPECT_EQ(job_named(plan, "run_001").reference, data + "/trav2/truth/poses_velodyne.tum");
}

// A KITTI job whose poses file changes is stale, and so is one whose format changes.
TEST(ExperimentSources, ChangedPosesOrFormatMakeTheJobStale) {
  const fs::path dir = test::scratch_dir("experiment_kitti_fingerprint");
  const std::string data = test::make_kitti_dataset(dir / "data").string();
  ExperimentConfig config;
  config.data_dir = data;
  const ExperimentJob before = job_named(make_plan(config, (dir / "out").string()), "run_000");
  EXPECT_NE(job_fingerprint(before).find("\"source\":{\"format\":\"kitti\""), std::string::npos) << job_fingerprint(before);
  const std::string fingerprint = job_fingerprint(before);
  test::write_text(dir / "data" / "poses" / "01.tum", "1.0 0 0 0 0 0 0 1\n");
  EXPECT_NE(job_fingerprint(before), fingerprint) << "the poses file is an input";
  const std::string rewritten = job_fingerprint(before);
  fs::create_directories(dir / "data" / "seq" / "01" / "pcd");
  test::write_text(dir / "data" / "seq" / "01" / "pcd" / "000000.pcd", "");
  fs::remove_all(dir / "data" / "seq" / "01" / "velodyne");
  const ExperimentJob after = job_named(make_plan(config, (dir / "out").string()), "run_000");
  EXPECT_EQ(after.source_format, "pcd");
  EXPECT_NE(job_fingerprint(after), rewritten);
}

TEST(ExperimentSources, KittiExperimentRunsAndItsReportSaysWhatIsNotAvailable) {
  const fs::path dir = test::scratch_dir("experiment_kitti_run");
  ExperimentConfig config;
  config.data_dir = test::make_kitti_dataset(dir / "data").string();
  config.methods = {"baseline", "combined"};
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  std::ostringstream log;
  ASSERT_EQ(run_plan(plan, test::make_fake_exe(dir), 2, log), 0) << log.str();
  std::vector<std::string> missing;
  const std::vector<RunResult> results = collect_results(plan, &missing);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(missing.empty());
  EXPECT_NEAR(results[0].ate_rmse, 0.0, 1e-9);  // the stand-in localises exactly at the poses
  std::ostringstream warnings;
  const std::string md = write_reports(plan, results, warnings);
  EXPECT_EQ(warnings.str(), "");
  EXPECT_NE(md.find("| data | 01 | not available (no truth) | – | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("the truth columns are the ground truth (ate_truth = ate_gt"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1: static map helps |"), std::string::npos) << md;
  // One reference, its ground truth: not two alike tables, neither called the simulator's truth.
  EXPECT_NE(md.find("### Profile `steadymap`, reference: ground truth as `align-gt` writes it"), std::string::npos) << md;
  EXPECT_EQ(md.find("reference: truth (the simulator's exact poses"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "out" / "fig3_boxplot.png"));

  // One map type and one method: no finding pairs two runs, and the report says so.
  config.map_types = {"static"};
  config.methods = {"combined"};
  const ExperimentPlan one = make_plan(config, (dir / "out1").string());
  ASSERT_EQ(run_plan(one, test::make_fake_exe(dir), 2, log), 0) << log.str();
  const std::string md1 = write_reports(one, collect_results(one, &missing), warnings);
  EXPECT_NE(md1.find("Findings: not available"), std::string::npos) << md1;
  EXPECT_EQ(md1.find("| 1: static map helps |"), std::string::npos) << md1;
}

// Index entries may name ROS 2 bags: their jobs pass --format mcap and the topics the entry gives;
// topics on another format are refused naming the entry.
TEST(ExperimentSources, BagEntriesPassTheFormatAndTheirTopics) {
  const fs::path dir = test::scratch_dir("experiment_bag_plan");
  const fs::path data = dir / "data";
  fs::create_directories(data / "bags");
  for (const char* bag : {"a.mcap", "b.mcap"}) std::ofstream((data / "bags" / bag).string()) << "not read when the plan is made";
  const auto index = [&](const std::string& extra) {
    std::ofstream(data / "preset.json") << R"({"traversals": [
      {"name": "a", "day": 0, "mapping": true, "format": "mcap", "path": "bags/a.mcap", "poses_topic": "/ground_truth", "odometry_topic": "/odom"},
      {"name": "b", "day": 3, "mapping": false, "format": "mcap", "path": "bags/b.mcap", "topic": "/points")" + extra + "}]}";
  };
  index("");
  ExperimentConfig config;
  config.data_dir = data.string();
  config.methods = {"baseline"};
  const std::string out = (dir / "out").string();
  const ExperimentPlan plan = make_plan(config, out);
  const std::string a = (data / "bags/a.mcap").string(), b = (data / "bags/b.mcap").string();
  EXPECT_EQ(job_named(plan, "map_data_a_baseline").argv,
            (Argv{"build", "--traversal", a, "--format", "mcap", "--poses-topic", "/ground_truth", "--odometry-topic", "/odom", "--map-type", "baseline",
                  "-o", out + "/data/maps/a_baseline.h5"}));
  EXPECT_EQ(job_named(plan, "gt_data_b").argv, (Argv{"align-gt", "--traversal", b, "--format", "mcap", "--topic", "/points", "-o", out + "/data/gt/b.tum"}));
  fs::remove_all(dir / "out");
  std::ofstream(data / "preset.json") << R"({"traversals": [{"name": "a", "day": 0, "mapping": true, "path": "bags/a.mcap", "format": "pcd", "topic": "/x"}]})";
  EXPECT_THROW(
      {
        try {
          (void)make_plan(config, out);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("topic: is for mcap traversals (bags)"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
}

}  // namespace
}  // namespace steadymap
