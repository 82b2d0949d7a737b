// --emit slurm|parallel (emit.h) and the city-scale build plan (map_build_plan.h): the scripts are
// run here with stand-ins for sbatch and steadymap that log their arguments, so what Slurm would be
// asked for (arrays, throttles, dependencies, resources) and what each task runs are known answers.
// The real engines run them in tests/e2e/cluster.py.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dataset_index.h"
#include "steadymap/experiment/emit.h"
#include "steadymap/experiment/map_build_plan.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/runner.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool has_line(const fs::path& path, const std::string& line) {
  for (const std::string& l : lines_of(path))
    if (l == line) return true;
  return false;
}

/// An executable shell script that appends its arguments, one call per line, to `log` and then runs `tail`.
std::string logging_tool(const fs::path& path, const fs::path& log, const std::string& tail) {
  test::write_text(path, "#!/bin/sh\necho \"$*\" >> '" + log.string() + "'\n" + tail);
  ::chmod(path.c_str(), 0755);
  return path.string();
}

/// Runs a shell command line; its exit status.
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The paper-like matrix (4 maps, 7 scores + 7 ground truths, 112 runs) as `experiment --emit` writes it.
ExperimentPlan paper_plan(const fs::path& dir, int threads_per_job) {
  test::make_dataset(dir / "data");
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.threads_per_job = threads_per_job;
  ExperimentPlan plan = make_plan(config, (dir / "out").string());
  plan.rerun = experiment_rerun("exp.yaml", {}, "out");
  plan.report = plan.rerun;
  plan.report.push_back("--report-only");
  return plan;
}

TEST(Emit, SlurmStagesAreArraysChainedWithAfterokThrottledAndSplitAtMaxArraySize) {
  const fs::path dir = test::scratch_dir("emit_slurm");
  const ExperimentPlan plan = paper_plan(dir, 0);
  ClusterRunConfig cluster;
  cluster.max_running = 3;
  cluster.memory = "2G";
  cluster.time = "01:30:00";
  cluster.partition = "short";
  cluster.sbatch_args = {"--account=lab"};
  cluster.max_array_size = 50;  // the 112 runs go in as arrays of 50, 50 and 12
  const std::string submit = emit_cluster_scripts(plan, ClusterEngine::kSlurm, cluster, "/opt/steadymap", (dir / "slurm").string(), dir.string());
  EXPECT_EQ(submit, (dir / "slurm" / "submit.sh").string());
  EXPECT_EQ(lines_of(dir / "slurm" / "prepare.jobs").size(), 4u + 14u);
  EXPECT_EQ(lines_of(dir / "slurm" / "runs.jobs").size(), 112u);
  EXPECT_EQ(lines_of(dir / "slurm" / "runs.jobs")[55], "run_055");

  // sbatch stand-in: logs the call, prints job ids 11, 12, ... as `sbatch --parsable` does (id;cluster).
  fs::create_directories(dir / "bin");
  logging_tool(dir / "bin" / "sbatch", dir / "sbatch.log",
               "n=$(wc -l < '" + (dir / "sbatch.log").string() + "')\necho \"$((10 + n));testcluster\"\n");
  ASSERT_EQ(shell("PATH='" + (dir / "bin").string() + "':$PATH '" + submit + "' --qos=normal > '" + (dir / "submit.out").string() + "'"), 0);
  const std::vector<std::string> calls = lines_of(dir / "sbatch.log");
  const std::vector<std::string> expected = {
      "--parsable --qos=normal --array=0-17%3 1_prepare.sbatch",
      "--parsable --qos=normal --dependency=afterok:11 --kill-on-invalid-dep=yes --array=0-49%3 2_runs.sbatch",
      "--parsable --qos=normal --dependency=afterok:11 --kill-on-invalid-dep=yes --export=ALL,STEADYMAP_TASK_OFFSET=50 --array=0-49%3 "
      "2_runs.sbatch",
      "--parsable --qos=normal --dependency=afterok:11 --kill-on-invalid-dep=yes --export=ALL,STEADYMAP_TASK_OFFSET=100 --array=0-11%3 "
      "2_runs.sbatch",
      "--parsable --qos=normal --dependency=afterok:12:13:14 --kill-on-invalid-dep=yes 3_report.sbatch"};
  EXPECT_EQ(calls, expected);
  EXPECT_TRUE(has_line(dir / "submit.out", "steadymap: submitted prepare 11, runs 12:13:14, report 15"));

  // Per-task resources: a build keeps 2 cores busy (reading + mapping), a run its 2 scoring threads.
  const fs::path prepare = dir / "slurm" / "1_prepare.sbatch";
  for (const std::string& line : std::vector<std::string>{"#SBATCH --cpus-per-task=2", "#SBATCH --mem=2G", "#SBATCH --time=01:30:00",
                                  "#SBATCH --partition=short", "#SBATCH --account=lab", "#SBATCH --chdir=" + dir.string(),
                                  "#SBATCH --output=" + (dir / "slurm" / "logs" / "prepare_%A_%a.log").string()}) {
    EXPECT_TRUE(has_line(prepare, line)) << line;
  }
  EXPECT_TRUE(has_line(dir / "slurm" / "2_runs.sbatch", "#SBATCH --cpus-per-task=2"));
  EXPECT_TRUE(has_line(dir / "slurm" / "3_report.sbatch", "exec /opt/steadymap experiment --config exp.yaml --out out --report-only"));
}

TEST(Emit, ATaskRunsTheJobOnItsLineOfTheStageAndNothingPastTheEnd) {
  const fs::path dir = test::scratch_dir("emit_task");
  const ExperimentPlan plan = paper_plan(dir, 1);
  const std::string exe = logging_tool(dir / "steadymap", dir / "steadymap.log", "");
  emit_cluster_scripts(plan, ClusterEngine::kSlurm, {}, exe, (dir / "slurm").string(), dir.string());
  const std::string runs = (dir / "slurm" / "2_runs.sbatch").string();
  ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=5 STEADYMAP_TASK_OFFSET=50 sh '" + runs + "'"), 0);
  ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=0 sh '" + runs + "'"), 0);
  EXPECT_EQ(shell("SLURM_ARRAY_TASK_ID=112 sh '" + runs + "' 2> /dev/null"), 2);
  EXPECT_EQ(lines_of(dir / "steadymap.log"),
            (std::vector<std::string>{"experiment --config exp.yaml --out out --job run_055", "experiment --config exp.yaml --out out --job run_000"}));
  // threads_per_job 1: a build asks for 2 cores (its reading thread), a run for 1.
  EXPECT_TRUE(has_line(dir / "slurm" / "1_prepare.sbatch", "#SBATCH --cpus-per-task=2"));
  EXPECT_TRUE(has_line(runs, "#SBATCH --cpus-per-task=1"));
}

TEST(Emit, ParallelRunsTheStagesInOrderWithAJoblogEachThatAChangedPlanDiscards) {
  const fs::path dir = test::scratch_dir("emit_parallel");
  ExperimentPlan plan = paper_plan(dir, 1);
  const fs::path p = dir / "par";
  ClusterRunConfig cluster;
  emit_cluster_scripts(plan, ClusterEngine::kParallel, cluster, "/opt/steadymap", p.string(), dir.string());
  std::vector<std::string> script = lines_of(p / "run.sh");
  ASSERT_GE(script.size(), 3u);
  const std::string job = " -q \"$@\" /opt/steadymap experiment --config exp.yaml --out out --job {} :::: ";
  EXPECT_EQ(script[script.size() - 3], "parallel --joblog " + (p / "prepare.joblog").string() + " --resume-failed -j 50%" + job + (p / "prepare.jobs").string());
  EXPECT_EQ(script[script.size() - 2], "parallel --joblog " + (p / "runs.joblog").string() + " --resume-failed -j 100%" + job + (p / "runs.jobs").string());
  EXPECT_EQ(script.back(), "/opt/steadymap experiment --config exp.yaml --out out --report-only");
  EXPECT_TRUE(has_line(p / "run.sh", "cd " + dir.string()));
  cluster.max_running = 3;
  emit_cluster_scripts(plan, ClusterEngine::kParallel, cluster, "/opt/steadymap", p.string(), dir.string());
  script = lines_of(p / "run.sh");
  EXPECT_NE(script[script.size() - 2].find(" --resume-failed -j 3 -q "), std::string::npos) << script[script.size() - 2];
  // Joblogs count jobs by line: kept while a stage's list is the same, removed when it changes.
  test::write_text(p / "prepare.joblog", "Seq\n");
  test::write_text(p / "runs.joblog", "Seq\n");
  plan.jobs.pop_back();
  emit_cluster_scripts(plan, ClusterEngine::kParallel, cluster, "/opt/steadymap", p.string(), dir.string());
  EXPECT_TRUE(fs::exists(p / "prepare.joblog"));
  EXPECT_FALSE(fs::exists(p / "runs.joblog"));
}

TEST(Emit, BadEnginesAndResourcesAreRefusedNamingThem) {
  EXPECT_THROW(parse_cluster_engine("pbs"), InputError);
  const fs::path dir = test::scratch_dir("emit_refused");
  const ExperimentPlan plan = paper_plan(dir, 1);
  ClusterRunConfig cluster;
  cluster.memory = "4 GB";
  try {
    emit_cluster_scripts(plan, ClusterEngine::kSlurm, cluster, "/opt/steadymap", (dir / "s").string(), dir.string());
    ADD_FAILURE() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cluster.memory: expected a size such as 4G or 500M, found '4 GB'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "s"));
}

TEST(MapBuildPlan, OneBuildPerTraversalInTheFirstOnesWorldFrameThenTheirMerge) {
  MapBuildRequest r;
  r.traversals = {"data/a", "data/b", "data/c/"};
  r.build_args = {"--map-type", "static"};
  r.output = "city.h5";
  r.threads = 2;
  ExperimentPlan plan = make_map_build_plan(r);
  EXPECT_EQ(plan.out_dir, "city.h5.plan");
  ASSERT_EQ(plan.jobs.size(), 4u);
  EXPECT_EQ(plan.jobs[2].id, "map_02_c");
  EXPECT_EQ(plan.jobs[2].argv, (std::vector<std::string>{"build", "--traversal", "data/c/", "--world-from", "data/a", "--threads", "2", "--map-type",
                                                         "static", "-o", "city.h5.plan/maps/02_c.h5", "-q"}));
  EXPECT_EQ(plan.jobs[2].cpus, 3);
  EXPECT_EQ(plan.jobs[3].id, "merge");
  EXPECT_EQ(plan.jobs[3].argv, (std::vector<std::string>{"merge", "city.h5.plan/maps/00_a.h5", "city.h5.plan/maps/01_b.h5",
                                                         "city.h5.plan/maps/02_c.h5", "-o", "city.h5"}));
  const std::vector<PlanStage> stages = plan_stages(plan);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].name, "prepare");
  EXPECT_EQ(stages[0].jobs.size(), 3u);
  EXPECT_EQ(stages[0].cpus, 3);
  EXPECT_EQ(stages[1].name, "merge");
  EXPECT_EQ(stages[1].cpus, 1);
  r.traversals.push_back("data/b/");
  EXPECT_THROW(make_map_build_plan(r), InputError);  // b twice
}

TEST(MapBuildPlan, TheRunnerMergesOnlyAfterEveryBuildAndPlanTxtNamesEachStagesLines) {
  const fs::path dir = test::scratch_dir("map_build_plan_run");
  for (const char* t : {"a", "b"}) fs::create_directories(dir / "data" / t);
  const std::string exe = logging_tool(dir / "steadymap", dir / "calls.log",
                                       "out=''\nwhile [ $# -gt 0 ]; do [ \"$1\" = -o ] && out=$2; shift; done\necho map > \"$out\"\n");
  MapBuildRequest r;
  r.traversals = {(dir / "data" / "a").string(), (dir / "data" / "b").string()};
  r.output = (dir / "city.h5").string();
  ExperimentPlan plan = make_map_build_plan(r);
  plan.rerun = {"build", "--traversal", "a", "--traversal", "b", "-o", "city.h5"};
  write_plan_files(plan, exe);
  const std::vector<std::string> txt = lines_of(dir / "city.h5.plan" / "plan.txt");
  EXPECT_EQ(txt[2], "#   1. prepare: 2 job(s), lines 5-6");
  EXPECT_EQ(txt[3], "#   2. merge: 1 job(s), lines 7-7");
  EXPECT_EQ(txt[4], exe + " build --traversal a --traversal b -o city.h5 --job map_00_a");
  EXPECT_EQ(txt[6], exe + " build --traversal a --traversal b -o city.h5 --job merge");
  std::ostringstream log;
  RunCounts counts;
  ASSERT_EQ(run_plan(plan, exe, 2, log, false, &counts), 0) << log.str();
  const std::vector<std::string> calls = lines_of(dir / "calls.log");
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[2].rfind("merge ", 0), 0u) << calls[2];
  EXPECT_TRUE(fs::exists(dir / "city.h5"));
  ASSERT_EQ(run_plan(plan, exe, 2, log, false, &counts), 0);  // again: all three fresh
  EXPECT_EQ(counts.reused, 3);
  EXPECT_EQ(lines_of(dir / "calls.log").size(), 3u);
}

}  // namespace
}  // namespace steadymap
