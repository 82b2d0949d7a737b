#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "experiment_plan_modes.h"
#include "number_checks.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/plan_checks.h"
#include "steadymap/experiment/process.h"
#include "steadymap/experiment/report.h"
#include "steadymap/experiment/runner.h"
#include "steadymap/formats/core/error.h"

namespace steadymap::cli {

void add_experiment_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment",
                                 "The paper's matrix: maps x map types x methods x localisation traversals; resumable");
  struct Args {
    std::string config, out;
    std::vector<std::string> data;
    int jobs = 1;
    bool report_only = false, require_fresh = false, quiet = false;
    PlanMode plan;
  };
  auto args = std::make_shared<Args>();
  reads(cmd->add_option("--config", args->config, "Experiment YAML (data_dir, map_types, methods, particles, seed, ...)"))->required();
  writes_folder(cmd->add_option("--out", args->out, "Output folder (plan, maps, runs, results)"))->required();
  reads(cmd->add_option("--data", args->data,
                  "Data set folder with a preset.json (written by `steadymap simulate`, or by hand for KITTI/PCD sequences: "
                  "docs/CONVENTIONS.md §2.3), once per world; overrides data_dir of the config"));
  checked(cmd->add_option("--jobs", args->jobs, "Jobs run at once on this machine"), {1, 1024, "", false, true})->capture_default_str();
  add_plan_mode_options(cmd, &args->plan, "run `steadymap experiment --config C --out D --job ID`, then the report,");
  cmd->add_flag("--require-fresh", args->require_fresh,
                "Reuse no stored result: run every job again (by default a job whose fingerprint - command line, tool "
                "version, inputs - is unchanged is reused)");
  cmd->add_flag("--report-only", args->report_only, "Only collect finished runs into results.csv / results.md / figures");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress display (failed jobs and errors are still reported)");
  cmd->callback([args] {
    ExperimentConfig config = read_experiment_config(args->config, /*require_data_dir=*/args->data.empty());
    config.data_dirs = args->data;
    ExperimentPlan plan = make_plan(config, args->out);
    refuse_degenerate_plan(config, plan);
    const ClusterRunConfig cluster = checked_cluster(args->plan, config.cluster);
    plan.rerun = experiment_rerun(args->config, args->data, args->out);
    plan.report = plan.rerun;
    plan.report.push_back("--report-only");
    const std::string exe = self_executable();
    write_plan_files(plan, exe);
    if (const auto said = run_plan_mode(plan, args->plan, cluster, exe, args->require_fresh, std::filesystem::current_path().string())) {
      std::cout << *said;
      return;
    }
    if (!args->report_only) {
      RunCounts counts;
      const int failed = run_with_display(plan, exe, args->jobs, args->require_fresh, args->quiet, &counts);
      std::cout << "jobs: " << counts_line(counts) << "\n";
      if (failed > 0) throw InputError("experiment: " + std::to_string(failed) + " job(s) failed; re-run to retry them");
    }
    std::vector<std::string> missing;
    const auto results = collect_results(plan, &missing);
    std::cout << write_reports(plan, results, std::cerr);
    if (!missing.empty()) std::cout << "\n" << missing.size() << " runs not finished yet\n";
    std::cout << "\nresults: " << args->out << "/results.md, results.csv, cells.csv, fig3_<profile>.png, ate_vs_days.png\n";
  });
}

}  // namespace steadymap::cli
