#include "experiment_plan_modes.h"

#include <iostream>
#include <sstream>
#include <streambuf>

#include "number_checks.h"
#include "output_roles.h"
#include "progress.h"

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

}  // namespace

void add_plan_mode_options(CLI::App* cmd, PlanMode* a, const std::string& runs) {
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
