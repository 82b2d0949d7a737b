#pragma once
// The paper's experiment (§V): mapping traversals × map types × localisation methods × localisation
// traversals. The plan is a list of independent jobs, each runnable as its own command line
// (`steadymap experiment --config C --out D --job ID`), so GNU parallel, xargs or a Slurm array can
// spread them; finished jobs leave a result file and a fingerprint of what made it, and are skipped when the
// experiment is run again unless the fingerprint changed (then they and their dependants are re-run).
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/experiment/config.h"

namespace steadymap {

enum class JobKind { kMap, kScore, kRun };

struct ExperimentJob {
  std::string id;                  ///< Unique and filesystem-safe, e.g. "run_003".
  JobKind kind = JobKind::kRun;
  std::vector<std::string> argv;   ///< The steadymap subcommand line (without the executable).
  std::string output;              ///< File whose existence means the job is done.
  bool stdout_is_output = false;   ///< The command prints its result; it is written atomically to `output`.
  std::string world;               ///< Name of the data set (folder name) the job belongs to.
  // Runs only:
  std::string map_traversal, map_type, method, localization_traversal;
  std::string localizer;           ///< Profile name (ExperimentConfig::localizers).
  std::string reference;           ///< The simulator's truth of the localisation traversal (ate_truth).
  std::string reference_gt;        ///< Its aligned radar ground truth (ate_gt, the paper's protocol).
  int days_between = 0;
  std::uint64_t seed = 0;          ///< The same for every map type, method and profile of one traversal (pairs).
};

struct ExperimentPlan {
  std::string out_dir;
  /// Maps first, then filter scores and ground-truth alignments (kind kScore), then localisation
  /// runs; per world, the runs world × profile × map traversal × map type × method × traversal.
  std::vector<ExperimentJob> jobs;
};

/// Builds the plan for a configuration; output paths under out_dir (out_dir/<world>/maps, scores,
/// gt; out_dir/runs/<id>). Run seeds: seed + 1000·k for the k-th localisation traversal of a world,
/// so that the runs a paired difference compares share their seed.
ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir);
/// Writes plan.json (every job with its command) and plan.txt (one shell line per job, phases in
/// order: all map jobs must finish before the runs start).
/// `data_overrides` (may be empty) are passed on as --data in plan.txt.
void write_plan_files(const ExperimentPlan& plan, const std::string& config_path, const std::vector<std::string>& data_overrides,
                      const std::string& steadymap_exe);

/// True when the job's result file exists and its stored fingerprint (fingerprint.h) is that of the job
/// as it would run now: same command line, tool version and inputs. A stale result is not done.
bool job_done(const ExperimentJob& job);

}  // namespace steadymap
