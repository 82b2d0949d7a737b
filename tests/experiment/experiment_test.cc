// The experiment matrix: plan size as in the paper, one command line per job, and resume after an
// interruption runs only the missing jobs (with a stand-in steadymap executable that logs its calls).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/plan_checks.h"
#include "steadymap/experiment/report.h"
#include "steadymap/experiment/runner.h"
#include "dataset_index.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;
using test::make_dataset;
using test::make_fake_exe;

/// Map, score (filter scores and ground truths) and run jobs of a plan.
std::tuple<int, int, int> count_kinds(const ExperimentPlan& plan) {
  int maps = 0, scores = 0, runs = 0;
  for (const ExperimentJob& job : plan.jobs) {
    maps += job.kind == JobKind::kMap;
    scores += job.kind == JobKind::kScore;
    runs += job.kind == JobKind::kRun;
  }
  return {maps, scores, runs};
}

/// A stand-in for steadymap that accepts every command line and logs it to <path>.log.
std::string accepting_tool(const fs::path& path) {
  test::write_text(path, "#!/bin/sh\necho \"$*\" >> '" + path.string() + ".log'\n");
  fs::permissions(path, fs::perms::owner_all);
  return path.string();
}

int count_calls(const fs::path& dir, const std::string& command) {
  std::ifstream in(dir / "calls.log");
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line == command;
  return n;
}

TEST(Experiment, PaperMatrixHas112RunsEachWithItsOwnCommandLine) {
  const fs::path dir = test::scratch_dir("experiment_plan");
  make_dataset(dir / "data");
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  const auto [maps, scores, runs] = count_kinds(plan);
  EXPECT_EQ(maps, 4);
  EXPECT_EQ(scores, 7 + 7);  // a filter score and an aligned ground truth per localisation traversal
  EXPECT_EQ(runs, 2 * 2 * 4 * 7);
  // Days between mapping (day 0 or 8) and localisation.
  const ExperimentJob& last = plan.jobs.back();
  EXPECT_EQ(last.map_traversal, "trav7");
  EXPECT_EQ(last.localization_traversal, "trav8");
  EXPECT_EQ(last.days_between, 0);
  EXPECT_EQ(plan.jobs[18].map_traversal, "trav0");
  EXPECT_EQ(plan.jobs[18].localization_traversal, "trav1");
  // The pairs of a paired difference share their seed: one per localisation traversal.
  EXPECT_EQ(plan.jobs[18].seed, 1u);
  EXPECT_EQ(plan.jobs[18 + 7].seed, 1u);  // the next method, the same traversal
  EXPECT_EQ(plan.jobs[19].seed, 1001u);
  ExperimentPlan with_command = plan;
  with_command.rerun = experiment_rerun("exp.yaml", {}, (dir / "out").string());
  const std::string exe = accepting_tool(dir / "steadymap");  // accepts the runs' command lines
  write_plan_files(with_command, exe);
  std::ifstream txt(dir / "out" / "plan.txt");
  int lines = 0;
  for (std::string line; std::getline(txt, line);) lines += line.rfind(exe + " experiment", 0) == 0;
  EXPECT_EQ(lines, 4 + 14 + 112);
}

// `mapping_traversals: 1`: the paper preset's stated subset, maps of the first mapping traversal only
// (2 map types x 4 methods x 7 traversals = 56 runs); every localisation traversal keeps its scores.
TEST(Experiment, MappingTraversalsKeepsTheFirstMapsOnly) {
  const fs::path dir = test::scratch_dir("experiment_plan_subset");
  make_dataset(dir / "data");
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.mapping_traversals = 1;
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  const auto [maps, scores, runs] = count_kinds(plan);
  for (const ExperimentJob& job : plan.jobs) {
    if (job.kind == JobKind::kRun) {
      EXPECT_EQ(job.map_traversal, "trav0");
    }
    if (job.kind == JobKind::kMap) {
      EXPECT_NE(job.id.find("trav0"), std::string::npos) << job.id;
    }
  }
  EXPECT_EQ(maps, 2);
  EXPECT_EQ(scores, 7 + 7);
  EXPECT_EQ(runs, 2 * 4 * 7);
}

TEST(Experiment, InterruptedExperimentCompletesOnlyTheMissingRuns) {
  const fs::path dir = test::scratch_dir("experiment_resume");
  make_dataset(dir / "data", 1);  // trav0 (mapping, day 0), trav1 (day 0), trav2 (day 1)
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.methods = {"baseline", "combined"};
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  const std::string exe = make_fake_exe(dir);
  std::ostringstream log;
  ASSERT_EQ(run_plan(plan, exe, 2, log), 0) << log.str();
  EXPECT_EQ(count_calls(dir, "build"), 2);
  EXPECT_EQ(count_calls(dir, "localize"), 1 * 2 * 2 * 2);
  std::vector<std::string> missing;
  std::vector<RunResult> results = collect_results(plan, &missing);
  ASSERT_EQ(results.size(), 8u);
  EXPECT_TRUE(missing.empty());
  EXPECT_NEAR(results[0].ate_rmse, 0.0, 1e-9);  // the stand-in returns the reference

  // "Interrupt": three runs lost their results. A second run does exactly those.
  for (int i : {1, 4, 6}) fs::remove(fs::path(plan.jobs[6 + i].output));  // 2 maps, 2 scores, 2 ground truths
  ASSERT_EQ(run_plan(plan, exe, 2, log), 0) << log.str();
  EXPECT_EQ(count_calls(dir, "build"), 2);
  EXPECT_EQ(count_calls(dir, "localize"), 8 + 3);
  results = collect_results(plan, &missing);
  EXPECT_EQ(results.size(), 8u);

  std::ostringstream warnings;
  const std::string md = write_reports(plan, results, warnings);
  EXPECT_EQ(warnings.str(), "");  // the plot script beside the test's bin/ folder, Debian's python3
  EXPECT_NE(md.find("| baseline |"), std::string::npos) << md;
  EXPECT_NE(md.find("| combined |"), std::string::npos);
  EXPECT_NE(md.find("0.9900"), std::string::npos);  // the filter score made it into the report
  EXPECT_TRUE(fs::exists(dir / "out" / "results.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "fig3_boxplot.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "ate_vs_days.png"));
}

// A result is reused only while its fingerprint (command line, version, inputs) holds.
TEST(Experiment, ChangedJobsAndTheirDependantsAreReRunNotReused) {
  const fs::path dir = test::scratch_dir("experiment_fingerprint");
  make_dataset(dir / "data", 1);  // trav0 (mapping), trav1, trav2: 2 maps, 2 scores, 2 ground truths, 2 x 2 x 2 runs
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.methods = {"baseline", "combined"};
  const std::string exe = make_fake_exe(dir);
  std::ostringstream log;
  RunCounts c;
  // The progress counts the jobs that run (done / total, the last call done == total).
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const JobProgressFn progress = [&](std::size_t done, std::size_t total, const std::string& detail) {
    calls.emplace_back(done, total);
    EXPECT_NE(detail.find(" done"), std::string::npos) << detail;
  };
  ASSERT_EQ(run_plan(make_plan(config, (dir / "out").string()), exe, 2, log, false, &c, progress), 0) << log.str();
  EXPECT_EQ(c.ran, 14);
  EXPECT_EQ(c.stale, 0);
  ASSERT_EQ(calls.size(), 14u);
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], std::make_pair(i + 1, std::size_t{14}));
  EXPECT_EQ(log.str(), "[experiment] " + counts_line(c) + "\n") << "no per-job lines when nothing failed";

  config.particles = 120;  // every run's command line changes; maps, scores and ground truths do not
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  calls.clear();
  ASSERT_EQ(run_plan(plan, exe, 2, log, false, &c, progress), 0) << log.str();
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), std::make_pair(std::size_t{8}, std::size_t{8})) << "the 6 reused jobs are not counted";
  EXPECT_EQ(c.reused, 6);
  EXPECT_EQ(c.ran, 8);
  EXPECT_EQ(c.stale, 8);
  EXPECT_EQ(count_calls(dir, "localize"), 16);
  EXPECT_EQ(counts_line(c), "reused 6 job(s) (fingerprint unchanged), ran 8 (8 of them stale: command, version or inputs changed), 0 failed");

  calls.clear();
  ASSERT_EQ(run_plan(plan, exe, 2, log, false, &c, progress), 0);
  EXPECT_EQ(c.reused, 14);
  EXPECT_EQ(c.ran, 0);
  EXPECT_TRUE(calls.empty()) << "nothing to run, nothing to show";

  // A changed input: the baseline map rewritten (other size) re-runs the 4 runs that read it.
  test::write_text(fs::path(plan.jobs[0].output), "another map\n");
  ASSERT_EQ(run_plan(plan, exe, 2, log, false, &c), 0);
  EXPECT_EQ(c.reused, 10);
  EXPECT_EQ(c.stale, 4);

  // --require-fresh reuses nothing; --job ID alone says what it did.
  ASSERT_EQ(run_plan(plan, exe, 2, log, /*require_fresh=*/true, &c), 0);
  EXPECT_EQ(c.reused, 0);
  EXPECT_EQ(c.ran, 14);
  EXPECT_EQ(run_job(plan.jobs.back(), exe), JobOutcome::kReused);
  EXPECT_EQ(run_job(plan.jobs.back(), exe, true), JobOutcome::kRanStale);
}

TEST(Experiment, DegeneratePlansAreRefused) {
  const fs::path dir = test::scratch_dir("experiment_degenerate");
  make_dataset(dir / "data", 1);
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  auto reason = [&](const ExperimentConfig& c) {
    try {
      refuse_degenerate_plan(c, make_plan(c, (dir / "out").string()));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(reason(config), "");
  ExperimentConfig no_types = config;
  no_types.map_types.clear();
  EXPECT_EQ(reason(no_types), "experiment: map_types is empty: the plan would have no runs");
  ExperimentConfig twice = config;
  twice.methods = {"baseline", "baseline"};
  EXPECT_EQ(reason(twice), "experiment: methods lists 'baseline' twice");
  fs::remove_all(dir / "data" / "trav2");
  EXPECT_NE(reason(config).find("'trav2': no folder"), std::string::npos) << reason(config);
}

TEST(Experiment, FailingJobIsReportedAndLeavesNoResult) {
  const fs::path dir = test::scratch_dir("experiment_fail");
  make_dataset(dir / "data", 1);
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  std::ostringstream log;
  EXPECT_GT(run_plan(plan, "/bin/false", 1, log), 0);
  EXPECT_NE(log.str().find("FAILED"), std::string::npos);
  for (const ExperimentJob& job : plan.jobs) EXPECT_FALSE(job_done(job)) << job.id;
}

// Results that no longer describe the runs never look current: a job that runs sets the reports
// aside first, so a failed or interrupted run leaves only the *.stale.* copies; a complete report
// removes them.
TEST(Experiment, AFailedReRunLeavesNoResultsThatLookCurrent) {
  const fs::path dir = test::scratch_dir("experiment_stale_reports");
  make_dataset(dir / "data", 1);
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.methods = {"baseline"};
  const ExperimentPlan plan = make_plan(config, (dir / "out").string());
  const fs::path out = dir / "out";
  std::ostringstream log, warnings;
  ASSERT_EQ(run_plan(plan, make_fake_exe(dir), 2, log), 0) << log.str();
  write_reports(plan, collect_results(plan, nullptr), warnings);
  ASSERT_TRUE(fs::exists(out / "results.csv"));
  const std::vector<char> csv = test::read_bytes(out / "results.csv");
  test::write_text(out / "fig3_steadymap.png", "a figure of the old results");

  EXPECT_GT(run_plan(plan, "/bin/false", 1, log, /*require_fresh=*/true), 0);
  for (const char* current : {"results.csv", "results.md", "cells.csv", "fig3_steadymap.png"}) EXPECT_FALSE(fs::exists(out / current)) << current;
  for (const char* stale : {"results.stale.csv", "results.stale.md", "cells.stale.csv"}) EXPECT_TRUE(fs::exists(out / stale)) << stale;
  EXPECT_EQ(test::read_bytes(out / "results.stale.csv"), csv);

  // A report with runs missing says so first and keeps the copies set aside.
  const std::string partial = write_reports(plan, {}, warnings);
  EXPECT_EQ(partial.rfind("# Experiment results\n\n**Incomplete**: 4 of 4 runs have no current result (not run yet, failed, or stale): "
                          "run_000, run_001, run_002, run_003. ",
                          0),
            0u)
      << partial;
  EXPECT_TRUE(fs::exists(out / "results.stale.csv"));

  ASSERT_EQ(run_plan(plan, make_fake_exe(dir), 2, log), 0) << log.str();
  const std::string complete = write_reports(plan, collect_results(plan, nullptr), warnings);
  EXPECT_EQ(complete.find("Incomplete"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "results.csv"));
  for (const char* stale : {"results.stale.csv", "results.stale.md", "cells.stale.csv"}) EXPECT_FALSE(fs::exists(out / stale)) << stale;
}

// localize_args are parsed by the localize command at plan time: here a stand-in that refuses a
// negative particle count the way `steadymap localize` does, and logs each command line it parses.
TEST(Experiment, RunsTheLocalizerRefusesAreRefusedBeforeThePlanIsWritten) {
  const fs::path dir = test::scratch_dir("experiment_localize_args");
  make_dataset(dir / "data", 1);
  const fs::path tool = dir / "steadymap";
  test::write_text(tool,
                   "#!/bin/sh\necho \"$*\" >> '" + (dir / "calls.log").string() + "'\n"
                   "for a in \"$@\"; do [ \"$a\" = -5 ] && { echo \"steadymap: error: --particles: expected a whole number in [1, 1000000], "
                   "found '-5'\" >&2; exit 2; }; done\nexit 0\n");
  fs::permissions(tool, fs::perms::owner_all);
  ExperimentConfig config;
  config.data_dir = (dir / "data").string();
  config.localizers = {{"steadymap", ""}, {"second", ""}};
  ExperimentPlan plan = make_plan(config, (dir / "out").string());
  ASSERT_NO_THROW(refuse_runs_the_localizer_rejects(plan, tool.string()));
  std::ifstream calls(dir / "calls.log");
  std::vector<std::string> lines;
  for (std::string line; std::getline(calls, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u) << "one command line per profile: its 16 runs parse alike";
  EXPECT_EQ(lines[0].rfind("localize --map ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[0].substr(lines[0].size() - 15), " --print-config") << lines[0];

  config.localize_args = {"--particles", "-5"};
  plan = make_plan(config, (dir / "out").string());
  try {
    write_plan_files(plan, tool.string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "experiment: localize_args and profile 'steadymap': `steadymap localize` refuses the runs' command line "
                                     "(run_000): --particles: expected a whole number in [1, 1000000], found '-5'");
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written";
  EXPECT_THROW(refuse_runs_the_localizer_rejects(plan, (dir / "no_such_tool").string()), InputError);
}

TEST(Experiment, TraversalNamesWithCommasOrQuotesAreQuotedInResultsCsv) {
  const fs::path dir = test::scratch_dir("experiment_csv_quoting");
  RunResult r;
  r.job.id = "run_000";
  r.job.world = "w";
  r.job.localizer = "steadymap";
  r.job.map_traversal = "day 0, morning";
  r.job.localization_traversal = "the \"second\"";
  r.job.map_type = "static";
  r.job.method = "combined";
  r.job.output = (dir / "runs" / "run_000" / "result.json").string();
  write_results_csv((dir / "results.csv").string(), {r});
  std::ifstream in(dir / "results.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row.rfind("w,steadymap,\"day 0, morning\",static,combined,\"the \"\"second\"\"\",0,0,", 0), 0u) << row;
}

TEST(Experiment, ConfigErrorsNameTheKey) {
  const fs::path dir = test::scratch_dir("experiment_config");
  test::write_text(dir / "bad.yaml", "data_dir: x\nmethods: [baseline, magic]\n");
  try {
    read_experiment_config((dir / "bad.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos) << e.what();
  }
  test::write_text(dir / "unknown.yaml", "data_dir: x\nparticels: 3\n");
  EXPECT_THROW(read_experiment_config((dir / "unknown.yaml").string()), InputError);
}

}  // namespace
}  // namespace steadymap
