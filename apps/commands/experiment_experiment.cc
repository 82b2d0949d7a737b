#include <iostream>
#include <memory>
#include <sstream>
#include <streambuf>

#include "commands.h"
#include "number_checks.h"
#include "progress.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/plan_checks.h"
#include "steadymap/experiment/process.h"
#include "steadymap/experiment/report.h"
#include "steadymap/experiment/runner.h"
#include "steadymap/formats/error.h"

namespace steadymap::cli {
namespace {

/// The runner's event lines (failed jobs, the counts) through the progress display, so on a terminal
/// they do not land in the middle of its bar.
class DisplayLines : public std::streambuf {
 public:
  explicit DisplayLines(Progress& display) : display_(display) {}
  ~DisplayLines() override {
    if (!line_.empty()) display_.line(line_);
  }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (traits_type::to_char_type(c) == '\n') {
      display_.line(line_);
      line_.clear();
    } else {
      line_ += traits_type::to_char_type(c);
    }
    return c;
  }

 private:
  Progress& display_;
  std::string line_;
};

/// run_plan with the one progress display over the jobs that run. Quiet: no display, and the event
/// lines only when a job failed (they hold its error), before the error itself.
int run_with_display(const ExperimentPlan& plan, const std::string& exe, int jobs, bool require_fresh, bool quiet,
                     RunCounts* counts) {
  if (quiet) {
    std::ostringstream events;
    const int failed = run_plan(plan, exe, jobs, events, require_fresh, counts);
    if (failed > 0) std::cerr << events.str() << std::flush;
    return failed;
  }
  Progress display("experiment", "jobs", false);
  DisplayLines lines(display);
  std::ostream log(&lines);
  return run_plan(plan, exe, jobs, log, require_fresh, counts,
                  [&display](std::size_t done, std::size_t total, const std::string& detail) { display.update(done, total, detail); });
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment",
                                 "The paper's matrix: maps x map types x methods x localisation traversals; resumable");
  struct Args {
    std::string config, out, job;
    std::vector<std::string> data;
    int jobs = 1;
    bool plan_only = false, report_only = false, require_fresh = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--config", args->config, "Experiment YAML (data_dir, map_types, methods, particles, seed, ...)")->required();
  cmd->add_option("--out", args->out, "Output folder (plan, maps, runs, results)")->required();
  cmd->add_option("--data", args->data,
                  "Data set folder (written by `steadymap simulate`), once per world; overrides data_dir of the config");
  checked(cmd->add_option("--jobs", args->jobs, "Jobs run at once on this machine"), {1, 1024, "", false, true})->capture_default_str();
  cmd->add_flag("--plan-only", args->plan_only, "Only write plan.json and plan.txt (one command line per job)");
  cmd->add_option("--job", args->job, "Run only this job of the plan (what plan.txt lines do)");
  cmd->add_flag("--require-fresh", args->require_fresh,
                "Reuse no stored result: run every job again (by default a job whose fingerprint - command line, tool "
                "version, inputs - is unchanged is reused)");
  cmd->add_flag("--report-only", args->report_only, "Only collect finished runs into results.csv / results.md / figures");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress display (failed jobs and errors are still reported)");
  cmd->callback([args] {
    ExperimentConfig config = read_experiment_config(args->config, /*require_data_dir=*/args->data.empty());
    config.data_dirs = args->data;
    const ExperimentPlan plan = make_plan(config, args->out);
    refuse_degenerate_plan(config, plan);
    const std::string exe = self_executable();
    write_plan_files(plan, args->config, args->data, exe);
    if (args->plan_only) {
      std::cout << plan.jobs.size() << " jobs written to " << args->out << "/plan.txt\n";
      return;
    }
    if (!args->job.empty()) {
      for (const ExperimentJob& job : plan.jobs) {
        if (job.id != args->job) continue;
        const JobOutcome outcome = run_job(job, exe, args->require_fresh);
        std::cout << "job " << job.id << ": "
                  << (outcome == JobOutcome::kReused     ? "reused (fingerprint unchanged)"
                      : outcome == JobOutcome::kRanStale ? "re-run (its stored result was stale)"
                                                         : "ran")
                  << "\n";
        return;
      }
      throw InputError("experiment: no job '" + args->job + "' in the plan (see " + args->out + "/plan.json)");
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
