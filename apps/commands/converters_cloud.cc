// steadymap cloud: concatenate Velodyne scans placed with ground-truth or INS poses (the SDK's
// build_pointcloud, correctly) and write them as PCD or PLY.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "steadymap/converters/point_cloud.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace steadymap::cli {
namespace {

struct CloudArgs {
  SourceOptions bag;
  std::string traversal, format, reference, poses = "gt", frame = "world", odometry = "auto", extrinsics, output;
  Timestamp from_us = 0, to_us = 0;
};

}  // namespace

void add_cloud_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "cloud", "Build a point cloud of Velodyne scans placed with GT or INS poses; write .pcd or .ply");
  auto args = std::make_shared<CloudArgs>();
  reads_folder(cmd->add_option("--traversal", args->traversal, "Traversal folder"))->required();
  cmd->add_option("--format", args->format, kFormatHelp);
  add_bag_options(cmd, &args->bag);
  cmd->add_option("--from", args->from_us, "First scan stamp (µs, inclusive); default: the first scan");
  cmd->add_option("--to", args->to_us, "Last scan stamp (µs, inclusive); default: the last scan");
  reads(cmd->add_option("--poses", args->poses, "Poses: gt (RobotCar: aligned radar ground truth; KITTI/PCD: their own poses) or ins; KITTI/PCD: FILE.tum"));
  cmd->add_option("--frame", args->frame, "Output frame: world, or sensor (the first scan's Velodyne frame, z down)");
  reads_folder(cmd->add_option("--reference-traversal", args->reference, "Traversal defining the world frame; default: --traversal"));
  reads(cmd->add_option("--odometry", args->odometry, "UTM odometry for the GT alignment: auto, ins or gps"));
  reads_folder(cmd->add_option("--extrinsics", args->extrinsics, "Folder with velodyne_left.txt, ins.txt, radar.txt"));
  writes(cmd->add_option("-o,--output", args->output, "Output file, .pcd or .ply"))->required();
  cmd->callback([args] {
    if (args->from_us < 0 || args->to_us < 0 || (args->to_us != 0 && args->to_us < args->from_us)) {
      throw InputError("cloud: expected 0 ≤ --from ≤ --to, found --from " + std::to_string(args->from_us) + " --to " +
                       std::to_string(args->to_us));
    }
    SourceOptions source_options = args->bag;
    source_options.format = args->format;
    CloudOptions options;
    options.poses.poses = parse_pose_argument(args->poses, {PoseSource::kGroundTruth, PoseSource::kIns}, &source_options);
    const std::unique_ptr<Source> source = open_source(args->traversal, source_options);
    options.from_us = args->from_us;
    options.to_us = args->to_us;
    options.frame = parse_cloud_frame(args->frame);
    options.poses.align_to = parse_pose_source(args->odometry, {PoseSource::kAuto, PoseSource::kIns, PoseSource::kGps}, "--odometry");
    options.poses.extrinsics_dir = args->extrinsics;
    if (source->georeferenced() && !args->reference.empty()) options.poses.world = open_source(args->reference)->world_frame();
    const PointCloud cloud = build_point_cloud(*source, options);
    write_point_cloud(args->output, cloud);
    std::printf("wrote %zu points (frame %s) to %s\n", cloud.size(), cloud.frame.c_str(), args->output.c_str());
  });
}

}  // namespace steadymap::cli
