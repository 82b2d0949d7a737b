#pragma once
// Runs experiment jobs as child processes of the steadymap executable (one process per job, so a
// crash stays in its job), in phases: maps, filter scores, localisation runs.
#include <ostream>
#include <string>

#include "steadymap/experiment/plan.h"

namespace steadymap {

/// Runs one job (skipped when done). For a run, evaluates its estimate against the reference and
/// writes result.json atomically; the job's stdout/stderr go to <output folder>/<id>.log.
/// Throws InputError when the job fails (its log is named in the message).
void run_job(const ExperimentJob& job, const std::string& steadymap_exe);

/// Runs every pending job with up to `parallel_jobs` at once, phase by phase, printing one progress
/// line per finished job (count, rate, ETA). Failed jobs are reported and counted; returns their number.
int run_plan(const ExperimentPlan& plan, const std::string& steadymap_exe, int parallel_jobs, std::ostream& log);

}  // namespace steadymap
