// The archive's root metadata and the checkpoint fingerprint of a build.
#include "build_metadata.h"

#include <filesystem>

namespace steadymap::build {
namespace fs = std::filesystem;

std::string fingerprint(const BuildOptions& o) {
  // Without num_threads: the map does not depend on it, so a resume may use another count.
  std::string f = "classes=" + o.map_classes.to_string() + "\nposes=" + std::to_string(static_cast<int>(o.poses)) +
                  "\nextrinsics=" + o.extrinsics_dir + "\nmax_scans=" + std::to_string(o.max_scans) + "\nlabels=" + o.labels.to_string() + "\n";
  if (!o.source.format.empty()) f += "format=" + o.source.format + "\n";
  if (!o.source.poses_tum.empty()) f += "poses_tum=" + fs::absolute(o.source.poses_tum).lexically_normal().string() + "\n";
  for (const std::string& t : o.traversals) f += "traversal=" + fs::absolute(t).lexically_normal().string() + "\n";
  return f + mapper_config_to_yaml(o.config, false);
}

ArchiveMetadata make_metadata(const BuildOptions& o, const Plan& plan, const NdtOmConfig& mc, const LabelTable& table) {
  ArchiveMetadata m;  // the map's parameters come from the builder (MapBuilder)
  m.georeference.utm_zone = plan.world.utm_zone;
  m.georeference.origin_ned = plan.world.origin_ned;
  m.georeference.origin_rpy = plan.world.origin_rpy;
  if (plan.world.source.rfind("gps", 0) == 0) {
    m.georeference.frame_definition =
        "world = UTM north-east-down axes, origin at the first GPS fix of the reference traversal (it has no ins.csv)";
  }
  m.georeference.frame_definition += " (" + plan.world.source + ")";
  std::string poses, partition, labels;
  std::uint64_t without_pose = 0;
  for (const TraversalPlan& t : plan.traversals) {
    m.sources.push_back({t.name, t.stamps.front(), t.stamps.back(), t.content_digest});
    poses += t.name + ": " + t.poses_used + "\n";
    const bool semantic = o.config.partition.semantic_filter && t.labelled;
    partition += t.name + ": semantic filter " + (semantic ? "on" : "off (no labels)") + ", dynamic filter " +
                 (o.config.partition.dynamic_filter ? "on" : "off") + "\n";
    labels += t.name + ": " + (t.labelled ? "" : "not used, incomplete: ") + t.labels.description + "\n";
    without_pose += t.without_pose;
  }
  m.extra["created_by"] = "steadymap build";
  m.extra["command_line"] = o.command_line;
  m.extra["poses"] = poses;
  m.extra["labels"] = labels;
  m.extra["partition"] = partition + "label table: " + (o.config.label_table.empty() ? "built-in " + table.name() : o.config.label_table);
  m.extra["free_space"] = mc.carve_with_all_rays
                              ? "carved by every ray, also rays ending on points outside the map classes (they prove the space before them empty)"
                              : "carved only by the rays of points in the map classes";
  m.extra["scans"] = std::to_string(plan.total_scans) + " used, " + std::to_string(without_pose) + " outside the poses' time span (not used)";
  m.extra["mapper_config"] = mapper_config_to_yaml(o.config, false);
  return m;
}

}  // namespace steadymap::build
