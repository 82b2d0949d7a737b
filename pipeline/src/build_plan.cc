#include "steadymap/pipeline/build_plan.h"

#include <cstdio>
#include <filesystem>

#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/radar_odometry.h"
#include "steadymap/converters/source_identity.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap {

PoseSource parse_pose_source(const std::string& name) {
  if (name == "gt") return PoseSource::kGroundTruth;
  if (name == "truth") return PoseSource::kTruth;
  throw InputError("--poses: expected 'gt' (aligned radar ground truth) or 'truth' (simulator truth), found " + quote_input(name));
}

PoseSource parse_pose_argument(const std::string& value, SourceOptions* source) {
  if (value == "gt" || value == "truth") return parse_pose_source(value);
  if (!std::filesystem::is_regular_file(value)) {
    throw InputError("--poses: expected 'gt', 'truth' or a TUM file of the sensor poses (kitti, pcd), found " + quote_input(value));
  }
  source->poses_tum = value;
  return PoseSource::kGroundTruth;
}

namespace build {

std::pair<std::size_t, std::size_t> Plan::locate(std::uint64_t global) const {
  for (std::size_t i = 0; i < traversals.size(); ++i) {
    if (global < traversals[i].stamps.size()) return {i, static_cast<std::size_t>(global)};
    global -= traversals[i].stamps.size();
  }
  return {traversals.size(), 0};
}

namespace {

SourceFormat detect_or_given(const std::string& dir, const SourceOptions& o) {
  return o.format.empty() || o.format == "auto" ? detect_source_format(dir) : parse_source_format(o.format);
}

void set_poses(const BuildOptions& options, const Traversal* reference, TraversalPlan* p) {
  const Traversal* robotcar = p->source->robotcar();
  if (!robotcar) {
    if (options.poses == PoseSource::kTruth) {
      throw InputError(located(p->dir, "", std::string("--poses truth is the simulator's truth of a RobotCar-layout traversal; this is a ") +
                                               to_string(p->source->format()) + " sequence (its own poses are the default)"));
    }
    if (!p->source->has_poses()) {
      throw InputError(located(p->dir, "", "expected sensor poses to build a map (KITTI poses.txt with calib.txt, or --poses FILE.tum), found none"));
    }
    p->poses = p->source->poses();
    p->poses_used = p->source->poses_description();
    return;
  }
  if (!reference) throw InputError(located(p->dir, "", "a RobotCar traversal needs a RobotCar world frame (--world-from a RobotCar traversal)"));
  if (options.poses == PoseSource::kTruth) {
    const std::string tum = p->dir + "/truth/poses_velodyne.tum";
    if (!std::filesystem::exists(tum)) {
      throw InputError(located(tum, "", "--poses truth needs the simulator's truth poses; this traversal has none (use --poses gt)"));
    }
    p->poses = SensorTrajectory(read_tum(tum), Eigen::Isometry3d::Identity());
    p->poses_used = "truth: " + tum + " (simulator, exact 6-DoF)";
    return;
  }
  // The steps of align_ground_truth (converters), without its Velodyne-stamp check: scans outside
  // the ground truth's span are counted and left out here instead of failing the build.
  const Traversal& t = *robotcar;
  const Extrinsics extrinsics = load_extrinsics(t.dir(), options.extrinsics_dir);
  const OdometrySource source = t.has_ins() ? OdometrySource::kIns : OdometrySource::kGps;
  std::size_t not_good = 0;
  const WorldFrame world = world_frame_of(*reference);
  const std::vector<StampedPosition> odometry = odometry_positions(t, source, world, extrinsics, &not_good);
  const Trajectory T_G_radar = chain_radar_odometry(t.read_radar_odometry());
  const AlignmentOptions alignment_options;
  const AlignmentResult alignment = fit_se2_ceres(match_pairs(T_G_radar, odometry, alignment_options), alignment_options);
  Trajectory T_world_radar = aligned_radar_trajectory(T_G_radar, alignment);
  if (source == OdometrySource::kIns) {
    T_world_radar = with_ins_elevation(T_world_radar, ins_trajectory(t.read_ins(), world), extrinsics.T_ins_radar());
  }
  p->poses = SensorTrajectory(std::move(T_world_radar), extrinsics.T_radar_velo());
  char rmse[64];
  std::snprintf(rmse, sizeof rmse, "%.3f", alignment.rmse_m);
  p->poses_used = std::string("gt: align-gt (radar ground truth, SE(2)") + (source == OdometrySource::kIns ? " with INS z, roll, pitch" : "") + ", aligned to " + to_string(source) +
                  " odometry, RMSE " + rmse + " m over " + std::to_string(alignment.num_pairs) + " pairs; extrinsics " +
                  extrinsics.source + ")";
}

void set_odometry(const BuildOptions& options, const WorldFrame& world, TraversalPlan* p) {
  if (!p->source->robotcar() || !p->source->robotcar()->has_ins()) {
    p->odometry_used = "the map's poses (no gps/ins.csv)";
    return;
  }
  const Traversal& t = *p->source->robotcar();
  std::size_t not_good = 0;
  p->ins = ins_odometry(t, world, options.extrinsics_dir, &not_good);
  p->has_ins = true;
  p->odometry_used = "INS " + t.ins_path() + " (" + std::to_string(not_good) + " rows not INS_SOLUTION_GOOD left out)";
}

}  // namespace

Plan make_plan(const BuildOptions& options) {
  if (options.traversals.empty()) throw InputError("build: expected at least one --traversal");
  Plan plan;
  const std::string world_dir = options.world_traversal.empty() ? options.traversals.front() : options.world_traversal;
  std::unique_ptr<Traversal> reference;
  if (detect_or_given(world_dir, options.source) == SourceFormat::kRobotCar) {
    reference = std::make_unique<Traversal>(world_dir);
    plan.world = world_frame_of(*reference);
  } else {
    plan.world.source = "the sensor poses' own frame of " + world_dir + " (not georeferenced)";
  }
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
    set_poses(options, reference.get(), &p);
    set_odometry(options, plan.world, &p);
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
