#pragma once
// The paper's experiment (§V): mapping traversals × map types × localisation methods × localisation
// traversals. The plan is a list of independent jobs, each runnable as its own command line
// (`steadymap experiment --config C --out D --job ID`), so GNU parallel or a Slurm array can spread
// them (emit.h writes the scripts); finished jobs leave a result file and a fingerprint of what made it, and are skipped when the
// experiment is run again unless the fingerprint changed (then they and their dependants are re-run).
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/experiment/config.h"
#include "steadymap/experiment/dataset_index.h"

namespace steadymap {

/// Maps (a build), scores (partition scores and aligned ground truths), localisation runs, and the
/// merge of per-traversal maps (a city-scale build plan, map_build_plan.h).
enum class JobKind { kMap, kScore, kRun, kMerge };

struct ExperimentJob {
  std::string id;                  ///< Unique and filesystem-safe, e.g. "run_003".
  JobKind kind = JobKind::kRun;
  std::vector<std::string> argv;   ///< The steadymap subcommand line (without the executable).
  std::string output;              ///< File whose existence means the job is done.
  /// The plan's output folder (ExperimentPlan::out_dir): the cache of its inputs' digests
  /// (fingerprint.h) and the reports made from its results (report.h) are there.
  std::string plan_dir;
  /// The plan folder holds reports made from the results (an experiment's; a city-scale build's
  /// plan folder does not): they are set aside before the job runs.
  bool plan_has_reports = false;
  bool stdout_is_output = false;   ///< The command prints its result; it is written atomically to `output`.
  std::string world;               ///< Name of the data set (folder name) the job belongs to.
  // The job's traversal as a source (dataset_index.h), for maps, scores and runs:
  std::string source_format;       ///< "robotcar", "kitti" or "pcd".
  std::string poses;               ///< kitti, pcd: the TUM poses the command reads (--poses), or "".
  std::string odometry;            ///< kitti, pcd runs: the TUM odometry (--odometry), or "" (derived, --odometry-seed).
  // Runs only:
  std::string map_traversal, map_type, method, localization_traversal;
  std::string localizer;           ///< Profile name (ExperimentConfig::localizers).
  /// The reference of ate_truth: the simulator's truth of the localisation traversal; a traversal
  /// without one (KITTI, PCD, a real RobotCar drive) has its ground truth here, reference_gt.
  std::string reference;
  /// Its ground truth as `align-gt` writes it (ate_gt): RobotCar, the radar ground truth aligned as
  /// the maps' poses are (the paper's protocol); KITTI, PCD, the source's own poses at the scan stamps.
  std::string reference_gt;
  int days_between = 0;
  std::uint64_t seed = 0;          ///< The same for every map type, method and profile of one traversal (pairs).
  int cpus = 1;                    ///< Cores the job keeps busy (the CPUs its cluster task asks for).
};

struct ExperimentPlan {
  std::string out_dir;
  /// Maps first, then filter scores and ground-truth alignments (kind kScore), then localisation
  /// runs; per world, the runs world × profile × map traversal × map type × method × traversal.
  std::vector<ExperimentJob> jobs;
  /// The steadymap arguments that make this plan again: job ID runs as `steadymap <rerun...> --job ID`
  /// (plan.txt and the scripts of --emit). The caller sets it: it knows its own command line.
  std::vector<std::string> rerun;
  /// The report after every job (the experiment's: rerun + --report-only); empty: none.
  std::vector<std::string> report;
};

/// Jobs of a plan that may all run at once, once every job of the stages before has finished.
struct PlanStage {
  std::string name;                        ///< "prepare" (maps, partition scores, ground truths), "runs" or "merge".
  std::vector<const ExperimentJob*> jobs;  ///< Into plan.jobs, in plan order.
  int cpus = 1;                            ///< The most cores any of its jobs keeps busy.
};

/// The plan's stages in order, empty ones left out: prepare (kMap, kScore), runs (kRun), merge (kMerge).
std::vector<PlanStage> plan_stages(const ExperimentPlan& plan);

/// Builds the plan for a configuration; output paths under out_dir (out_dir/<world>/maps, scores,
/// gt; out_dir/runs/<id>). Run seeds: seed + 1000·k for the k-th localisation traversal of a world,
/// so that the runs a paired difference compares share their seed (and, for KITTI/PCD traversals
/// without odometry, the noise of the odometry derived from their poses: --odometry-seed).
/// Per source: RobotCar maps are built in the world frame of the data set's first traversal
/// (--world-from), KITTI/PCD maps in their poses' frame; jobs of KITTI/PCD traversals pass --format
/// (and --poses, --odometry where the index gives them), RobotCar ones only a --format the index
/// names. Partition scores only for traversals with the simulator's truth.
ExperimentPlan make_plan(const ExperimentConfig& config, const std::string& out_dir);
/// `experiment --config C [--data D]... --out O`: the rerun arguments of an experiment's plan.
std::vector<std::string> experiment_rerun(const std::string& config_path, const std::vector<std::string>& data_overrides,
                                          const std::string& out_dir);
/// Writes plan.json (every job with its command) and plan.txt (one shell line per job,
/// `steadymap_exe <plan.rerun> --job ID`, stages in order: see plan_stages in emit.h), once
/// `steadymap_exe` accepted the runs' command lines (refuse_runs_the_localizer_rejects, plan_checks.h).
void write_plan_files(const ExperimentPlan& plan, const std::string& steadymap_exe);

/// True when the job's result file exists and its stored fingerprint (fingerprint.h) is that of the job
/// as it would run now: same command line, tool version and inputs. A stale result is not done.
bool job_done(const ExperimentJob& job);

}  // namespace steadymap
