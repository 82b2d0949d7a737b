#pragma once
// Runs experiment jobs as child processes of the steadymap executable (one process per job, so a
// crash stays in its job), in phases: maps, then filter scores and aligned ground truths, then
// localisation runs, then merges (of a city-scale build plan's per-traversal maps).
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

#include "steadymap/experiment/plan.h"

namespace steadymap {

/// What a job did: reused its stored result (fingerprint unchanged), ran for the first time, or ran
/// again because its stored result was stale (command line, tool version or an input changed).
enum class JobOutcome { kReused, kRan, kRanStale };

/// Counts of one run_plan, for the report line.
struct RunCounts {
  int reused = 0, ran = 0, stale = 0, failed = 0;  ///< `stale` counts the re-runs among `ran`.
};

/// Runs one job unless its result is fresh (job_done: output present, fingerprint unchanged); with
/// `require_fresh` every job runs. The old result and fingerprint are removed before the job runs, the
/// plan's reports set aside (retire_reports, report.h: they no longer describe the results), and the
/// new fingerprint stored after it succeeded. For a run, evaluates its estimate against the
/// reference and writes result.json atomically; the job's stdout/stderr go to <output folder>/<id>.log.
/// Throws InputError when the job fails (its log is named in the message).
JobOutcome run_job(const ExperimentJob& job, const std::string& steadymap_exe, bool require_fresh = false);

/// Progress of run_plan: `done` of `total` jobs that run (reused ones are not counted); `detail` names
/// the job that just finished ("run_004 done"). Called under run_plan's lock, so one at a time. The
/// total is an upper bound until the last phase: a later phase's reused jobs leave it when the phase
/// starts (its fingerprints need the earlier phases' outputs); the last call has done == total.
using JobProgressFn = std::function<void(std::size_t done, std::size_t total, const std::string& detail)>;

/// Runs every job that is not fresh with up to `parallel_jobs` at once, phase by phase (a run's
/// fingerprint is taken after the maps' phase, so a re-built map re-runs its runs). `log` gets the
/// events: a FAILED line per failed job with its error, and one line with the counts at the end; the
/// periodic progress (jobs done / total) goes to `progress` (the CLI shows it with rate and ETA).
/// Failed jobs are reported and counted; returns their number (also in `counts` when given).
int run_plan(const ExperimentPlan& plan, const std::string& steadymap_exe, int parallel_jobs, std::ostream& log,
             bool require_fresh = false, RunCounts* counts = nullptr, const JobProgressFn& progress = {});

/// "reused 3 jobs (fingerprint unchanged), ran 2 (1 of them stale: re-run), 0 failed".
std::string counts_line(const RunCounts& counts);

}  // namespace steadymap
