#pragma once
// What a command whose work is a plan of jobs (experiment, and build over several traversals) does
// with the written plan instead of running it here: write cluster scripts (--emit), only say where
// the plan is (--plan-only), or run one of its jobs (--job, what a plan.txt line does).
#include <optional>
#include <string>
#include <vector>

#include "steadymap/experiment/config.h"
#include "steadymap/experiment/plan.h"
#include "steadymap/experiment/runner.h"

namespace steadymap {

struct PlanMode {
  bool plan_only = false;
  std::string job;                ///< Run only this job.
  std::vector<std::string> emit;  ///< ENGINE DIR: write the scripts of a cluster engine into DIR.
  int max_running = -1;           ///< Tasks of a stage at once with emit (-1: the config's).
  /// Whether one of the modes was asked for.
  bool requested() const { return plan_only || !job.empty() || !emit.empty(); }
};

/// The cluster settings of an emit: `cluster` (the config's) with max_running over it, checked
/// together with the engine's name, so that a bad one is refused before anything is written.
ClusterRunConfig checked_cluster(const PlanMode& mode, ClusterRunConfig cluster);

/// Carries out the mode on a plan whose files are written: emit writes the scripts with `cluster`
/// (checked_cluster; their tasks run in `task_dir`), plan_only does nothing more, job runs that job
/// (every time with `require_fresh`). Returns what to tell the user, or nullopt when no mode was
/// asked for (the caller then runs the plan). InputError for a job the plan does not hold.
std::optional<std::string> run_plan_mode(const ExperimentPlan& plan, const PlanMode& mode, const ClusterRunConfig& cluster,
                                         const std::string& exe, bool require_fresh, const std::string& task_dir);

}  // namespace steadymap
