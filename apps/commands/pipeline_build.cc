// steadymap build: traversals → NDT-OM map archive (baseline δm = {S,E,D} or static δm = {S}).
#include <cstdio>
#include <iostream>
#include <memory>

#include "progress.h"
#include "commands.h"
#include "number_checks.h"
#include "steadymap/formats/error.h"
#include "steadymap/pipeline/map_build.h"

namespace steadymap::cli {
namespace {

struct BuildArgs {
  std::vector<std::string> traversals;
  std::string format, map_type, classes, poses = "gt", world_traversal, config, extrinsics, output, checkpoint_dir, labels;
  int threads = 0;
  std::uint64_t checkpoint_every = 0, max_scans = 0;
  bool resume = false, quiet = false;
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

}  // namespace

void add_build_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("build", "Build an NDT-OM map archive from traversals (ground-truth poses, partition f_d, free-space carving)");
  auto a = std::make_shared<BuildArgs>();
  cmd->add_option("--traversal", a->traversals, "Traversal folder (repeatable; the first defines the world frame)")->required();
  cmd->add_option("--world-from", a->world_traversal, "Traversal whose first INS pose defines the world frame (default: the first --traversal)");
  cmd->add_option("--map-type", a->map_type, "baseline (δm = S,E,D) or static (δm = S, needs labels: see --labels)");
  cmd->add_option("--labels", a->labels, kLabelsHelp);
  cmd->add_option("--classes", a->classes, "δm as letters, e.g. S or S,E (instead of --map-type)");
  cmd->add_option("--format", a->format, kFormatHelp);
  cmd->add_option("--poses", a->poses, "gt: RobotCar's aligned radar ground truth, a KITTI/PCD source's own poses (default); truth: simulator "
                                       "truth/poses_velodyne.tum; FILE.tum: a KITTI/PCD source's sensor poses (z up, like VIEWPOINT)");
  cmd->add_option("--config", a->config, "YAML configuration (see pipeline/config/build_default.yaml)");
  cmd->add_option("--extrinsics", a->extrinsics, "Extrinsics folder; default <traversal>/extrinsics, else the SDK values");
  checked(cmd->add_option("--threads", a->threads, "Ray-traversal threads, 1 or 2 (the map does not depend on it; reading and mapping already run on two threads)"), {1, 256, "", false, true});
  checked(cmd->add_option("--checkpoint-every", a->checkpoint_every, "Write a checkpoint every N scans (0 = never)"), NumberRange{0, 1e12, "", false, true});
  cmd->add_option("--checkpoint-dir", a->checkpoint_dir, "Checkpoint folder; default <output>.checkpoint");
  cmd->add_flag("--resume", a->resume, "Continue a killed build from its checkpoint (without one: start from the first scan)");
  checked(cmd->add_option("--max-scans", a->max_scans, "Use at most N scans per traversal (0 = all)"), NumberRange{0, 1e12, "", false, true});
  cmd->add_flag("-q,--quiet", a->quiet, "No progress display");
  cmd->add_option("-o,--output", a->output, "Output archive (.h5)")->required();
  cmd->callback([a, &app] {
    BuildOptions o;
    o.traversals = a->traversals;
    o.world_traversal = a->world_traversal;
    o.output = a->output;
    o.map_classes = map_classes(*a);
    o.labels = LabelSelection::parse(a->labels);
    o.source.format = a->format;
    o.poses = parse_pose_argument(a->poses, &o.source);
    o.extrinsics_dir = a->extrinsics;
    if (!a->config.empty()) o.config = load_mapper_config(a->config);
    if (a->threads > 0) o.config.map.num_threads = a->threads;
    o.checkpoint_dir = a->checkpoint_dir;
    o.checkpoint_every = a->checkpoint_every;
    o.resume = a->resume;
    o.max_scans = a->max_scans;
    o.command_line = "steadymap build";
    for (const std::string& t : a->traversals) o.command_line += " --traversal " + t;
    o.command_line += " --classes " + o.map_classes.to_string() + " --poses " + a->poses + " -o " + a->output;
    if (!a->config.empty()) o.command_line += " --config " + a->config;
    if (!a->world_traversal.empty()) o.command_line += " --world-from " + a->world_traversal;
    if (!a->labels.empty()) o.command_line += " --labels " + a->labels;
    if (!a->format.empty()) o.command_line += " --format " + a->format;
    (void)app;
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
