// steadymap align-gt: the radar ground truth of a traversal, aligned to its UTM odometry with
// Ceres (paper §V-B), written as the Velodyne poses T_world_velo at the scan stamps (TUM).
#include <cstdio>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "steadymap/converters/gt_alignment.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap::cli {
namespace {

struct AlignGtArgs {
  SourceOptions bag;
  std::string traversal, format, poses, reference, odometry = "auto", extrinsics, loss = "none", output;
  double loss_scale_m = 2.0;
};

RobustLoss parse_loss(const std::string& name) {
  if (name == "none") return RobustLoss::kNone;
  if (name == "huber") return RobustLoss::kHuber;
  if (name == "cauchy") return RobustLoss::kCauchy;
  throw InputError("--loss: expected 'none', 'huber' or 'cauchy', found '" + name + "'");
}

}  // namespace

void add_align_gt_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "align-gt",
      "Align the radar ground truth to UTM odometry (Ceres SE(2)) and write T_world_velo at the scan stamps");
  auto args = std::make_shared<AlignGtArgs>();
  reads_folder(cmd->add_option("--traversal", args->traversal,
                  "Traversal folder (gt/radar_odometry.csv, gps/, velodyne_left.timestamps)"))
      ->required();
  cmd->add_option("--format", args->format, kFormatHelp);
  add_bag_options(cmd, &args->bag);
  reads(cmd->add_option("--poses", args->poses, "KITTI/PCD: the sensor poses from this TUM file (z up) instead of poses.txt / VIEWPOINT"));
  reads_folder(cmd->add_option("--reference-traversal", args->reference,
                  "Traversal whose first GOOD INS pose (else first GPS fix) is the world frame; default: --traversal"));
  reads(cmd->add_option("--odometry", args->odometry,
                  "UTM odometry to align to: auto (ins if gps/ins.csv exists), ins or gps"));
  reads_folder(cmd->add_option(
      "--extrinsics", args->extrinsics,
      "Folder with velodyne_left.txt, ins.txt, radar.txt; default: <traversal>/extrinsics, else the SDK values"));
  cmd->add_option("--loss", args->loss, "Robust loss: none, huber or cauchy");
  checked(cmd->add_option("--loss-scale", args->loss_scale_m, "Scale of the robust loss (m)"), {0, 1e6, "m", /*lo_open=*/true});
  writes(cmd->add_option("-o,--output", args->output, "Output TUM file of T_world_velo"))->required();
  cmd->callback([args] {
    SourceOptions source_options = args->bag;
    source_options.format = args->format;
    source_options.poses_tum = args->poses;
    const std::unique_ptr<Source> source = open_source(args->traversal, source_options);
    PoseOptions options;
    options.align_to = parse_pose_source(args->odometry, {PoseSource::kAuto, PoseSource::kIns, PoseSource::kGps}, "--odometry");
    options.extrinsics_dir = args->extrinsics;
    options.alignment.loss = parse_loss(args->loss);
    options.alignment.loss_scale_m = args->loss_scale_m;
    if (source->georeferenced() && !args->reference.empty()) options.world = open_source(args->reference)->world_frame();
    const std::vector<Timestamp>& stamps = source->stamps();  // poses are written at the scan stamps
    const SourcePoses poses = source->ground_truth(options);
    if (!poses.failure.empty()) throw InputError("align-gt: " + poses.failure);
    std::size_t outside = 0;
    const Trajectory at_scans = poses.at(stamps, &outside);
    write_tum(args->output, at_scans);
    std::printf("%s%-16s%zu, path length %.2f m (%zu scans outside the poses' time span: no pose)\nwrote           %s\n", poses.report.c_str(),
                (poses.sensor + " poses").c_str(), at_scans.size(), path_length(at_scans), outside, args->output.c_str());
  });
}

}  // namespace steadymap::cli
