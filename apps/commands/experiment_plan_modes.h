#pragma once
// The options of a command whose work is a plan of jobs (experiment, and build over several
// traversals): the plan modes (steadymap/experiment/plan_modes.h), or the plan run here with the
// progress display.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/plan_modes.h"
#include "steadymap/experiment/runner.h"

namespace steadymap::cli {

/// Adds --plan-only, --job, --emit and --max-running into *mode; `runs` names what the plan runs (for the help).
void add_plan_mode_options(CLI::App* cmd, PlanMode* mode, const std::string& runs);

/// run_plan with the one progress display over the jobs that run (quiet: none; the event lines
/// only when a job failed, before the error).
int run_with_display(const ExperimentPlan& plan, const std::string& exe, int jobs, bool require_fresh, bool quiet, RunCounts* counts);

}  // namespace steadymap::cli
