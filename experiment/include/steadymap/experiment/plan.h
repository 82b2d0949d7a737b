#pragma once
// The paper's experiment (§V): mapping traversals × map types × localisation methods × localisation
// traversals. The plan is a list of independent jobs, each runnable as its own command line
// (`steadymap experiment --config C --out D --job ID`), so GNU parallel, xargs or a Slurm array can
// spread them; finished jobs leave a result file and are skipped when the experiment is run again.
#include <cstdint>
#include <string>
#include <vector>

namespace steadymap {

struct ExperimentConfig {
  std::string data_dir;        ///< Output folder of `steadymap simulate` (holds preset.json).
  std::vector<std::string> map_types{"baseline", "static"};
  std::vector<std::string> methods{"baseline", "filtered", "static", "combined"};
  int particles = 500;         ///< Particles per localisation run.
  std::uint64_t seed = 1;      ///< Base seed; each run derives its own from it and its index.
  int threads_per_job = 0;     ///< --threads given to each job (0: the job's default).
  std::vector<std::string> build_args;     ///< Extra arguments for `steadymap build`.
  std::vector<std::string> localize_args;  ///< Extra arguments for `steadymap localize`.
};

/// Reads an experiment YAML file (keys as in ExperimentConfig; data_dir relative to the file, and
/// optional when the caller supplies it).
ExperimentConfig read_experiment_config(const std::string& path, bool require_data_dir = true);

struct TraversalEntry {
  std::string name;   ///< e.g. 2019-01-10-11-46-21-radar-oxford-10k
  std::string path;   ///< Folder of the traversal.
  int day = 0;        ///< Days since the first traversal's day.
  bool mapping = false;
};

/// The traversals of a simulated data set, from <data_dir>/preset.json.
std::vector<TraversalEntry> read_dataset_index(const std::string& data_dir);

enum class JobKind { kMap, kScore, kRun };

struct ExperimentJob {
  std::string id;                  ///< Unique and filesystem-safe, e.g. "run_003".
  JobKind kind = JobKind::kRun;
  std::vector<std::string> argv;   ///< The steadymap subcommand line (without the executable).
  std::string output;              ///< File whose existence means the job is done.
  bool stdout_is_output = false;   ///< The command prints its result; it is written atomically to `output`.
  // Runs only:
  std::string map_traversal, map_type, method, localization_traversal, reference;
  int days_between = 0;
};

struct ExperimentPlan {
  std::string out_dir;
  std::vector<ExperimentJob> jobs;  ///< Maps first, then filter scores, then localisation runs.
};

/// Builds the plan for a configuration; output paths under out_dir.
ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir);
/// Writes plan.json (every job with its command) and plan.txt (one shell line per job, phases in
/// order: all map jobs must finish before the runs start).
/// `data_override` (may be empty) is passed on as --data in plan.txt.
void write_plan_files(const ExperimentPlan& plan, const std::string& config_path, const std::string& data_override,
                      const std::string& steadymap_exe);

/// True when the job's result file exists.
bool job_done(const ExperimentJob& job);

/// Per-run result, as stored in runs/<id>/result.json.
struct RunResult {
  ExperimentJob job;
  double ate_rmse = 0, rpe_rmse = 0, ate_max = 0, convergence_time = 0, wall_time = 0;
  bool converged = false;
};

/// Reads the results of the finished runs (missing ones are listed in `missing`).
std::vector<RunResult> collect_results(const ExperimentPlan& plan, std::vector<std::string>* missing);

/// results.csv, results.md (Table III layout + filter scores) and the figures (via python3/matplotlib).
/// Returns the Markdown table text.
std::string write_reports(const ExperimentPlan& plan, const std::vector<RunResult>& results);

}  // namespace steadymap
