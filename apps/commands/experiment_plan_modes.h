#pragma once
// The options of a command whose work is a plan of jobs (experiment, and build over several
// traversals): write the plan, run one of its jobs, write cluster scripts, or run it here.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "steadymap/experiment/config.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/runner.h"

namespace steadymap::cli {

struct PlanModeArgs {
  bool plan_only = false;
  std::string job;                 ///< --job ID
  std::vector<std::string> emit;   ///< --emit ENGINE DIR
  int max_running = -1;            ///< --max-running N (-1: the config's)
};

/// Adds --plan-only, --job, --emit and --max-running; `runs` names what the plan runs (for the help).
void add_plan_mode_options(CLI::App* cmd, PlanModeArgs* args, const std::string& runs);
/// Whether one of those options was given.
bool plan_mode_requested(const PlanModeArgs& args);

/// The cluster settings of --emit: `cluster` (the config's) with --max-running over it, checked
/// together with the engine's name, so that a bad one is refused before anything is written.
ClusterRunConfig checked_cluster(const PlanModeArgs& args, ClusterRunConfig cluster);

/// With --emit: writes the scripts with `cluster` (checked_cluster; tasks run in the current folder) and says how to start them;
/// with --plan-only: says where the plan is; with --job: runs that job (every time with
/// `require_fresh`). Returns false when none of them was given (the caller then runs the plan).
/// The plan files must be written already.
bool handle_plan_modes(const ExperimentPlan& plan, const PlanModeArgs& args, const ClusterRunConfig& cluster, const std::string& exe,
                       bool require_fresh);

/// run_plan with the one progress display over the jobs that run (quiet: none; the event lines
/// only when a job failed, before the error).
int run_with_display(const ExperimentPlan& plan, const std::string& exe, int jobs, bool require_fresh, bool quiet, RunCounts* counts);

}  // namespace steadymap::cli
