// steadymap export-bag: a sequence (any --format) written as a ROS 2 bag in MCAP: its scans in the
// sensor frame, its poses (/ground_truth), its odometry (/odom, /tf) and the sensor's mount
// (/tf_static), to play in rviz2 or Foxglove (converters/bag_writer.h).
#include <cstdio>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "steadymap/converters/bag_writer.h"
#include "steadymap/converters/source.h"

namespace steadymap::cli {
namespace {

struct ExportBagArgs {
  SourceOptions source;
  std::string traversal, poses = "gt", reference, extrinsics, compression = "zstd", output;
};

}  // namespace

void add_export_bag_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export-bag", "Write a sequence as a ROS 2 bag (MCAP): scans, poses, odometry and tf");
  auto args = std::make_shared<ExportBagArgs>();
  reads_folder(cmd->add_option("--traversal", args->traversal, "Sequence folder (or bag)"))->required();
  cmd->add_option("--format", args->source.format, kFormatHelp);
  add_bag_options(cmd, &args->source);
  reads(cmd->add_option("--poses", args->poses, "The poses of /ground_truth: gt, truth or ins (RobotCar), or a KITTI/PCD TUM file"));
  reads_folder(cmd->add_option("--reference-traversal", args->reference, "RobotCar: the traversal defining the world frame; default: --traversal"));
  reads_folder(cmd->add_option("--extrinsics", args->extrinsics, "Folder with velodyne_left.txt, ins.txt, radar.txt"));
  cmd->add_option("--compression", args->compression, "Chunk compression: zstd, lz4 or none")->capture_default_str();
  writes(cmd->add_option("-o,--output", args->output, "Output bag (.mcap)"))->required();
  cmd->callback([args] {
    BagWriteOptions options;
    options.compression = args->compression;
    SourceOptions source_options = args->source;
    options.poses.poses = parse_pose_argument(args->poses, {PoseSource::kGroundTruth, PoseSource::kTruth, PoseSource::kIns}, &source_options);
    options.poses.extrinsics_dir = args->extrinsics;
    const std::unique_ptr<Source> source = open_source(args->traversal, source_options);
    if (source->georeferenced() && !args->reference.empty()) options.poses.world = open_source(args->reference)->world_frame();
    const BagWriteSummary s = write_bag(*source, args->output, options);
    std::printf("wrote %zu scans, %zu poses, %zu odometry poses (%s chunks) to %s\n", s.scans, s.poses, s.odometry, args->compression.c_str(),
                args->output.c_str());
  });
}

}  // namespace steadymap::cli
