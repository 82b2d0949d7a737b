#include "steadymap/pipeline/build_plan.h"

#include "steadymap/converters/source_identity.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {

namespace build {

std::pair<std::size_t, std::size_t> Plan::locate(std::uint64_t global) const {
  for (std::size_t i = 0; i < traversals.size(); ++i) {
    if (global < traversals[i].stamps.size()) return {i, static_cast<std::size_t>(global)};
    global -= traversals[i].stamps.size();
  }
  return {traversals.size(), 0};
}

namespace {

/// The traversal's map poses and the odometry of its dynamic filter, both asked of its source.
void set_poses(const BuildOptions& options, const WorldFrame& world, TraversalPlan* p) {
  PoseOptions asked;
  asked.poses = options.poses;
  asked.world = world;
  asked.extrinsics_dir = options.extrinsics_dir;
  SourcePoses poses = p->source->ground_truth(asked);
  p->poses = std::move(poses.trajectory);
  p->poses_used = std::move(poses.description);
  if (!p->source->has_odometry()) {
    p->odometry_used = "the map's poses (no gps/ins.csv)";
    return;
  }
  SourcePoses odometry = p->source->odometry(asked);
  p->ins = std::move(odometry.trajectory);
  p->has_ins = true;
  p->odometry_used = std::move(odometry.description);
}

}  // namespace

Plan make_plan(const BuildOptions& options) {
  if (options.traversals.empty()) throw InputError("build: expected at least one --traversal");
  Plan plan;
  const std::string world_dir = options.world_traversal.empty() ? options.traversals.front() : options.world_traversal;
  plan.world = open_source(world_dir, options.source)->world_frame();
  plan.traversals.reserve(options.traversals.size());
  std::vector<const Source*> sources;
  for (const std::string& dir : options.traversals) {
    sources.push_back(plan.traversals.emplace_back(dir, options.source).source.get());
  }
  const std::vector<std::uint64_t> digests = refuse_repeated_recordings(sources, "--traversal");
  for (std::size_t i = 0; i < plan.traversals.size(); ++i) {
    TraversalPlan& p = plan.traversals[i];
    const std::string& dir = p.dir;
    p.name = p.source->name();
    p.content_digest = digests[i];
    set_poses(options, plan.world, &p);
    for (Timestamp s : p.source->stamps()) {
      if (!p.poses.covers(s)) {
        ++p.without_pose;
        continue;
      }
      if (options.max_scans && p.stamps.size() >= options.max_scans) break;
      p.stamps.push_back(s);
    }
    if (p.stamps.empty()) throw InputError(located(dir, "", "no scan lies within the poses' time span"));
    p.labels = resolve_labels(options.labels, p.source, p.stamps, options.config.auto_labels);
    p.labelled = p.labels.complete();
    if (!p.labelled && options.map_classes != ClassSet::all()) {
      const std::string need = "map classes " + options.map_classes.to_string() + " need a label for every scan";
      const std::string where = p.labels.kind == TraversalLabels::Kind::kFiles ? p.labels.dir : dir;
      throw InputError(located(where, "", p.labels.why_incomplete(p.stamps.size(), need) +
                                              " (only a baseline map, --map-type baseline, can be built)"));
    }
    plan.total_scans += p.stamps.size();
  }
  return plan;
}

}  // namespace build
}  // namespace steadymap
