// steadymap build: traversals → NDT-OM map archive (baseline δm = {S,E,D} or static δm = {S}).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "progress.h"
#include "command_line.h"
#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/shell_words.h"
#include "steadymap/pipeline/map_build.h"
#ifdef STEADYMAP_WITH_EXPERIMENT
#include "experiment_plan_modes.h"
#include "steadymap/experiment/map_build_plan.h"
#include "steadymap/experiment/process.h"
#endif

namespace steadymap::cli {
namespace {

struct BuildArgs {
  SourceOptions bag;
  std::vector<std::string> traversals;
  std::string format, map_type, classes, poses = "gt", world_traversal, config, extrinsics, output, checkpoint_dir, labels;
  int threads = 0;
  std::uint64_t checkpoint_every = 0, max_scans = 0;
  bool resume = false, quiet = false;
#ifdef STEADYMAP_WITH_EXPERIMENT
  PlanMode plan;
  std::string plan_dir;
  int jobs = 0;  ///< --jobs N (0: not given: one build of every traversal)
#endif
};

ClassSet map_classes(const BuildArgs& a) {
  if (!a.map_type.empty() && !a.classes.empty()) throw InputError("build: give --map-type or --classes, not both");
  if (a.map_type == "baseline" || (a.map_type.empty() && a.classes.empty())) return ClassSet::all();
  if (a.map_type == "static") return ClassSet::static_only();
  if (!a.map_type.empty()) throw InputError("--map-type: expected 'baseline' or 'static', found '" + a.map_type + "'");
  return ClassSet::parse(a.classes);
}

/// The one progress display (progress.h) with the build's memory and output counts.
ProgressFn progress_display(bool quiet) {
  if (quiet) return {};
  auto display = std::make_shared<Progress>("build", "scans", false);
  return [display](const BuildProgress& p) {
    char detail[96];
    std::snprintf(detail, sizeof detail, "%.2f M cells in memory, %zu submaps written", p.cells_in_memory / 1e6, p.submaps_written);
    display->update(p.scans_done, p.scans_total, detail);
  };
}

#ifdef STEADYMAP_WITH_EXPERIMENT
/// The options of the plan itself, which its jobs do not get.
const std::set<std::string> kPlanOptions = {"--plan-only", "--job", "--emit", "--max-running", "--jobs", "--plan-dir", "--quiet"};

/// The options every traversal's build of a plan gets: all that were given but the traversals, the
/// output, the plan's own and those the plan sets per job (threads, checkpoints).
std::vector<std::string> forwarded_options(const CLI::App& cmd) {
  std::set<std::string> except = kPlanOptions;
  except.insert({"--traversal", "--world-from", "--output", "--threads", "--checkpoint-dir", "--resume"});
  return given_arguments(cmd, except);
}

/// build --plan-only / --job / --emit / --jobs N: a job per traversal and their merge (map_build_plan.h).
void run_build_plan(const BuildArgs& a, const CLI::App& cmd) {
  if (!a.checkpoint_dir.empty() || a.resume) {
    throw InputError("build: --checkpoint-dir and --resume are per build; a plan's builds keep checkpoints with --checkpoint-every");
  }
  MapBuildRequest r;
  r.traversals = a.traversals;
  r.world_from = a.world_traversal;
  r.build_args = forwarded_options(cmd);
  if (a.checkpoint_every) r.build_args.push_back("--resume");  // a task killed and run again continues its build
  r.output = a.output;
  r.plan_dir = a.plan_dir;
  r.threads = a.threads;
  const ClusterRunConfig cluster = checked_cluster(a.plan, ClusterRunConfig{});
  ExperimentPlan plan = make_map_build_plan(r);
  plan.rerun = {"build"};
  const std::vector<std::string> given = given_arguments(cmd, kPlanOptions);
  plan.rerun.insert(plan.rerun.end(), given.begin(), given.end());
  plan.rerun.insert(plan.rerun.end(), {"--plan-dir", plan.out_dir});
  const std::string exe = self_executable();
  write_plan_files(plan, exe);
  if (const auto said = run_plan_mode(plan, a.plan, cluster, exe, false, std::filesystem::current_path().string())) {
    std::cout << *said;
    return;
  }
  RunCounts counts;
  const int failed = run_with_display(plan, exe, a.jobs, false, a.quiet, &counts);
  std::cout << "jobs: " << counts_line(counts) << "\n";
  if (failed > 0) throw InputError("build: " + std::to_string(failed) + " job(s) failed; re-run to retry them (logs beside their maps)");
  std::cout << "wrote " << a.output << ": the merge of " << a.traversals.size() << " per-traversal maps (plan and maps in " << plan.out_dir
            << ")\n";
}
#endif

}  // namespace

void add_build_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("build", "Build an NDT-OM map archive from traversals (ground-truth poses, partition f_d, free-space carving)");
  auto a = std::make_shared<BuildArgs>();
  reads_folder(cmd->add_option("--traversal", a->traversals, "Traversal folder (repeatable; the first defines the world frame)"))->required();
  reads_folder(cmd->add_option("--world-from", a->world_traversal, "Traversal whose first INS pose defines the world frame (default: the first --traversal)"));
  cmd->add_option("--map-type", a->map_type, "baseline (δm = S,E,D) or static (δm = S, needs labels: see --labels)");
  reads_folder(cmd->add_option("--labels", a->labels, kLabelsHelp));
  cmd->add_option("--classes", a->classes, "δm as letters, e.g. S or S,E (instead of --map-type)");
  cmd->add_option("--format", a->format, kFormatHelp);
  add_bag_options(cmd, &a->bag);
  reads(cmd->add_option("--poses", a->poses, "gt: RobotCar's aligned radar ground truth, a KITTI/PCD source's own poses (default); truth: simulator "
                                                  "truth/poses_velodyne.tum; FILE.tum: a KITTI/PCD source's sensor poses (z up, like VIEWPOINT)"));
  reads(cmd->add_option("--config", a->config, "YAML configuration (see pipeline/config/build_default.yaml)"));
  reads_folder(cmd->add_option("--extrinsics", a->extrinsics, "Extrinsics folder; default <traversal>/extrinsics, else the SDK values"));
  checked(cmd->add_option("--threads", a->threads, "Ray-traversal threads (at most 2 are used; the map does not depend on it; reading and mapping already run on two threads)"), {1, 256, "", false, true});
  checked(cmd->add_option("--checkpoint-every", a->checkpoint_every, "Write a checkpoint every N scans (0 = never)"), NumberRange{0, 1e12, "", false, true});
  writes_folder(cmd->add_option("--checkpoint-dir", a->checkpoint_dir, "Checkpoint folder; default <output>.checkpoint"));
  cmd->add_flag("--resume", a->resume, "Continue a killed build from its checkpoint (without one: start from the first scan)");
  checked(cmd->add_option("--max-scans", a->max_scans, "Use at most N scans per traversal (0 = all)"), NumberRange{0, 1e12, "", false, true});
  cmd->add_flag("-q,--quiet", a->quiet, "No progress display");
  writes(cmd->add_option("-o,--output", a->output, "Output archive (.h5)"))->required();
#ifdef STEADYMAP_WITH_EXPERIMENT
  add_plan_mode_options(cmd, &a->plan, "run `steadymap build ... --job ID` (one build per traversal, then the merge)");
  writes_folder(cmd->add_option("--plan-dir", a->plan_dir, "With a plan: folder of plan.json, plan.txt and the per-traversal maps (default <output>.plan)"));
  checked(cmd->add_option("--jobs", a->jobs,
                          "Build each traversal as its own job, N at once, then merge their maps into the output (the plan of "
                          "--plan-only, run here; without it one build of all traversals)"),
          {1, 1024, "", false, true});
#endif
  cmd->callback([a, cmd] {
    // Files named after the output (<output>.checkpoint, <output>.plan) need a real path beside it.
    const bool beside_output = a->checkpoint_every > 0 && a->checkpoint_dir.empty();
#ifdef STEADYMAP_WITH_EXPERIMENT
    const bool plan_beside_output = (a->plan.requested() || a->jobs > 0) && a->plan_dir.empty();
#else
    const bool plan_beside_output = false;
#endif
    if (is_special_file(a->output) && (beside_output || plan_beside_output)) {
      throw InputError("-o " + a->output + ": a device or FIFO has no folder for " +
                       std::string(beside_output ? "<output>.checkpoint (give --checkpoint-dir)" : "<output>.plan (give --plan-dir)"));
    }
#ifdef STEADYMAP_WITH_EXPERIMENT
    if (a->plan.requested() || a->jobs > 0) {
      run_build_plan(*a, *cmd);
      return;
    }
#endif
    BuildOptions o;
    o.traversals = a->traversals;
    o.world_traversal = a->world_traversal;
    o.output = a->output;
    o.map_classes = map_classes(*a);
    o.labels = LabelSelection::parse(a->labels);
    o.source = a->bag;
    o.source.format = a->format;
    o.poses = parse_pose_argument(a->poses, {PoseSource::kGroundTruth, PoseSource::kTruth}, &o.source);
    o.extrinsics_dir = a->extrinsics;
    if (!a->config.empty()) o.config = load_mapper_config(a->config);
    if (a->threads > 0) o.config.map.num_threads = a->threads;
    o.checkpoint_dir = a->checkpoint_dir;
    o.checkpoint_every = a->checkpoint_every;
    o.resume = a->resume;
    o.max_scans = a->max_scans;
    o.command_line = shell_words(given_arguments(*cmd));
    o.command_line.insert(0, "steadymap build ");
    const BuildSummary s = build_map(o, progress_display(a->quiet));
    std::printf("wrote %s: %zu submaps, %zu cells, δm = %s\n", s.output.c_str(), s.submaps, s.cells, o.map_classes.to_string().c_str());
    std::printf("scans %llu (%llu outside the poses' time span, not used), points %llu, fused %llu\n",
                static_cast<unsigned long long>(s.scans), static_cast<unsigned long long>(s.scans_without_pose),
                static_cast<unsigned long long>(s.points), static_cast<unsigned long long>(s.points_fused));
    std::printf("time %.1f s, %.1f scans/s%s, peak RSS %.0f MB\n", s.seconds, s.scans_per_second,
                s.resumed ? " (resumed)" : a->resume ? " (--resume: no checkpoint was there, built from the first scan)" : "",
                s.peak_rss_mb);
    std::printf("poses %s", s.poses_used.c_str());
  });
}

}  // namespace steadymap::cli
