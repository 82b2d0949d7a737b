#include "steadymap/experiment/runner.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "steadymap/experiment/fingerprint.h"
#include "steadymap/experiment/process.h"
#include "steadymap/experiment/report.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/formats/core/trajectory_metrics.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

void write_run_result(const ExperimentJob& job, const std::string& estimate_path, double wall_time) {
  const Trajectory estimate = read_tum(estimate_path);
  const EvaluationResult r = evaluate_trajectory(estimate, read_tum(job.reference));
  // The paper's protocol: the same estimate against the traversal's aligned radar ground truth.
  const EvaluationResult gt = evaluate_trajectory(estimate, read_tum(job.reference_gt));
  nlohmann::json j = {{"id", job.id},
                      {"world", job.world},
                      {"localizer", job.localizer},
                      {"seed", job.seed},
                      {"ate_truth", r.ate_rmse},
                      {"ate_gt", gt.ate_rmse},
                      {"rpe_gt", gt.rpe_rmse},
                      {"map_traversal", job.map_traversal},
                      {"map_type", job.map_type},
                      {"method", job.method},
                      {"localization_traversal", job.localization_traversal},
                      {"days_between", job.days_between},
                      {"ate_rmse", r.ate_rmse},
                      {"ate_max", r.ate_max},
                      {"ate_rmse_converged", r.ate_rmse_converged},
                      {"rpe_rmse", r.rpe_rmse},
                      {"converged", r.converged},
                      {"convergence_time", r.convergence_time},
                      {"associated", r.associated},
                      {"wall_time", wall_time}};
  write_text_atomically(job.output, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

}  // namespace

JobOutcome run_job(const ExperimentJob& job, const std::string& exe, bool require_fresh) {
  const std::string fingerprint = job_fingerprint(job);
  const std::string stored = stored_fingerprint(job);
  const bool present = fs::exists(job.output);
  if (!require_fresh && present && stored == fingerprint) return JobOutcome::kReused;
  const bool stale = present || !stored.empty();
  // A stale result must not survive a failed re-run: remove it and its fingerprint first, and set
  // aside the reports made from the results as they were.
  fs::remove(fingerprint_path(job));
  fs::remove(job.output);
  if (job.plan_has_reports) retire_reports(job.plan_dir);
  const fs::path dir = fs::path(job.output).parent_path().empty() ? fs::path(".") : fs::path(job.output).parent_path();
  fs::create_directories(dir);
  const std::string log_path = (dir / (job.id + ".log")).string();
  fs::remove(log_path);
  const auto start = std::chrono::steady_clock::now();
  const std::string stdout_tmp = job.stdout_is_output ? temporary_path_for(job.output) : std::string();
  const int status = spawn_and_wait(exe, job.argv, log_path, stdout_tmp);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!stdout_tmp.empty()) {
    if (status == 0) fs::rename(stdout_tmp, job.output);
    else fs::remove(stdout_tmp);
    forget_temporary(stdout_tmp);
  }
  if (status != 0) {
    throw InputError("experiment: job " + job.id + " failed with status " + std::to_string(status) + " (log: " + log_path + ")");
  }
  if (job.kind == JobKind::kRun) {
    write_run_result(job, (dir / "estimate.tum").string(), wall);
  } else if (!fs::exists(job.output)) {
    throw InputError("experiment: job " + job.id + " exited 0 but did not write " + job.output);
  }
  store_fingerprint(job, fingerprint);
  return stale ? JobOutcome::kRanStale : JobOutcome::kRan;
}

std::string counts_line(const RunCounts& c) {
  return "reused " + std::to_string(c.reused) + " job(s) (fingerprint unchanged), ran " + std::to_string(c.ran) + " (" +
         std::to_string(c.stale) + " of them stale: command, version or inputs changed), " + std::to_string(c.failed) +
         " failed";
}

int run_plan(const ExperimentPlan& plan, const std::string& exe, int parallel_jobs, std::ostream& log, bool require_fresh,
             RunCounts* counts, const JobProgressFn& progress) {
  int failures = 0;
  RunCounts c;
  std::mutex mutex;
  // Jobs to run: all of them until a phase finds some of its jobs fresh (reused).
  std::size_t finished = 0, total = plan.jobs.size();
  for (JobKind phase : {JobKind::kMap, JobKind::kScore, JobKind::kRun, JobKind::kMerge}) {
    std::vector<const ExperimentJob*> pending;
    bool in_plan = false;  // a plan without merges (an experiment's) skips that phase, and so on
    for (const ExperimentJob& job : plan.jobs) {
      if (job.kind != phase) continue;
      in_plan = true;
      if (!require_fresh && job_done(job)) ++c.reused, --total;
      else pending.push_back(&job);
    }
    if (!in_plan) continue;
    if (pending.empty()) {
      if (progress && finished > 0 && finished == total) progress(finished, total, "");  // the last phase reused all
      continue;
    }
    std::atomic<std::size_t> next{0};
    std::size_t finished_in_phase = 0;
    auto worker = [&] {
      for (std::size_t i; (i = next++) < pending.size();) {
        std::string error;
        JobOutcome outcome = JobOutcome::kRan;
        try {
          outcome = run_job(*pending[i], exe, require_fresh);
        } catch (const std::exception& e) {
          error = e.what();
        }
        std::lock_guard<std::mutex> lock(mutex);
        ++finished, ++finished_in_phase;
        if (error.empty()) {
          if (outcome == JobOutcome::kReused) ++c.reused;
          else ++c.ran, c.stale += outcome == JobOutcome::kRanStale;
        } else {
          log << "[experiment] " << finished_in_phase << "/" << pending.size() << " " << pending[i]->id << " FAILED\n"
              << "  " << error << "\n";
          log.flush();
          ++failures;
        }
        if (progress) {
          progress(finished, total,
                   pending[i]->id + (!error.empty() ? " FAILED" : outcome == JobOutcome::kRanStale ? " done (re-run: was stale)" : " done"));
        }
      }
    };
    std::vector<std::thread> threads;
    for (int t = 0; t < std::max(1, parallel_jobs); ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    if (failures > 0) break;  // runs need the maps, a merge its maps
  }
  c.failed = failures;
  log << "[experiment] " << counts_line(c) << "\n";
  log.flush();
  if (counts) *counts = c;
  return failures;
}

}  // namespace steadymap
