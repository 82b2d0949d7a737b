#include "steadymap/experiment/plan_modes.h"

#include "steadymap/experiment/emit.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

const char* outcome_text(JobOutcome outcome) {
  switch (outcome) {
    case JobOutcome::kReused: return "reused (fingerprint unchanged)";
    case JobOutcome::kRanStale: return "re-run (its stored result was stale)";
    case JobOutcome::kRan: break;
  }
  return "ran";
}

}  // namespace

ClusterRunConfig checked_cluster(const PlanMode& mode, ClusterRunConfig cluster) {
  if (mode.max_running >= 0) cluster.max_running = mode.max_running;
  if (mode.emit.empty()) return cluster;
  parse_cluster_engine(mode.emit[0]);
  if (std::string error = cluster.validate(); !error.empty()) throw InputError("--emit: " + error);
  return cluster;
}

std::optional<std::string> run_plan_mode(const ExperimentPlan& plan, const PlanMode& mode, const ClusterRunConfig& cluster,
                                         const std::string& exe, bool require_fresh, const std::string& task_dir) {
  if (!mode.emit.empty()) {
    const std::string script = emit_cluster_scripts(plan, parse_cluster_engine(mode.emit[0]), cluster, exe, mode.emit[1], task_dir);
    return std::to_string(plan.jobs.size()) + " jobs in " + std::to_string(plan_stages(plan).size()) + " stage(s) (" + plan.out_dir +
           "/plan.txt); start them with\n  " + script + "\n";
  }
  if (mode.plan_only) return std::to_string(plan.jobs.size()) + " jobs written to " + plan.out_dir + "/plan.txt\n";
  if (mode.job.empty()) return std::nullopt;
  for (const ExperimentJob& job : plan.jobs) {
    if (job.id == mode.job) return "job " + job.id + ": " + outcome_text(run_job(job, exe, require_fresh)) + "\n";
  }
  const std::string command = plan.rerun.empty() ? "steadymap" : plan.rerun.front();
  throw InputError(command + ": no job '" + mode.job + "' in the plan (see " + plan.out_dir + "/plan.json)");
}

}  // namespace steadymap
