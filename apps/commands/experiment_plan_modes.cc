#include "experiment_plan_modes.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <streambuf>

#include "number_checks.h"
#include "output_roles.h"
#include "progress.h"
#include "steadymap/experiment/emit.h"
#include "steadymap/formats/core/error.h"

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

void run_one_job(const ExperimentPlan& plan, const std::string& id, const std::string& exe, bool require_fresh, const std::string& command) {
  for (const ExperimentJob& job : plan.jobs) {
    if (job.id != id) continue;
    const JobOutcome outcome = run_job(job, exe, require_fresh);
    std::cout << "job " << job.id << ": "
              << (outcome == JobOutcome::kReused     ? "reused (fingerprint unchanged)"
                  : outcome == JobOutcome::kRanStale ? "re-run (its stored result was stale)"
                                                     : "ran")
              << "\n";
    return;
  }
  throw InputError(command + ": no job '" + id + "' in the plan (see " + plan.out_dir + "/plan.json)");
}

}  // namespace

void add_plan_mode_options(CLI::App* cmd, PlanModeArgs* a, const std::string& runs) {
  cmd->add_flag("--plan-only", a->plan_only, "Only write plan.json and plan.txt (one command line per job)");
  cmd->add_option("--job", a->job, "Run only this job of the plan (what plan.txt lines do)");
  writes_folder(cmd->add_option("--emit", a->emit,
                  "slurm DIR: write Slurm job arrays (one per stage, chained with afterok) and DIR/submit.sh; parallel DIR: "
                  "DIR/run.sh for GNU parallel. Their tasks " + runs + " from this folder"))
      ->expected(2)
      ->type_name("ENGINE DIR");
  checked(cmd->add_option("--max-running", a->max_running,
                          "With --emit: tasks of a stage at once (Slurm %N, parallel -j N; 0: unthrottled / one per core)"),
          {0, 100000, "", false, true});
}

bool plan_mode_requested(const PlanModeArgs& a) { return a.plan_only || !a.job.empty() || !a.emit.empty(); }

ClusterRunConfig checked_cluster(const PlanModeArgs& a, ClusterRunConfig cluster) {
  if (a.max_running >= 0) cluster.max_running = a.max_running;
  if (a.emit.empty()) return cluster;
  parse_cluster_engine(a.emit[0]);
  if (std::string error = cluster.validate(); !error.empty()) throw InputError("--emit: " + error);
  return cluster;
}

bool handle_plan_modes(const ExperimentPlan& plan, const PlanModeArgs& a, const ClusterRunConfig& cluster, const std::string& exe,
                       bool require_fresh) {
  if (!a.emit.empty()) {
    const ClusterEngine engine = parse_cluster_engine(a.emit[0]);
    const std::string script = emit_cluster_scripts(plan, engine, cluster, exe, a.emit[1], std::filesystem::current_path().string());
    std::cout << plan.jobs.size() << " jobs in " << plan_stages(plan).size() << " stage(s) (" << plan.out_dir << "/plan.txt); start them with\n  "
              << script << "\n";
    return true;
  }
  if (a.plan_only) {
    std::cout << plan.jobs.size() << " jobs written to " << plan.out_dir << "/plan.txt\n";
    return true;
  }
  if (!a.job.empty()) {
    run_one_job(plan, a.job, exe, require_fresh, plan.rerun.empty() ? "steadymap" : plan.rerun.front());
    return true;
  }
  return false;
}

int run_with_display(const ExperimentPlan& plan, const std::string& exe, int jobs, bool require_fresh, bool quiet, RunCounts* counts) {
  if (quiet) {
    std::ostringstream events;
    const int failed = run_plan(plan, exe, jobs, events, require_fresh, counts);
    if (failed > 0) std::cerr << events.str() << std::flush;
    return failed;
  }
  Progress display(plan.rerun.empty() ? "experiment" : plan.rerun.front(), "jobs", false);
  DisplayLines lines(display);
  std::ostream log(&lines);
  return run_plan(plan, exe, jobs, log, require_fresh, counts,
                  [&display](std::size_t done, std::size_t total, const std::string& detail) { display.update(done, total, detail); });
}

}  // namespace steadymap::cli
