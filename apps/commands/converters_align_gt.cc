// steadymap align-gt: the radar ground truth of a traversal, aligned to its UTM odometry with
// Ceres (paper §V-B), written as the Velodyne poses T_world_velo at the scan stamps (TUM).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap::cli {
namespace {

struct AlignGtArgs {
  std::string traversal, format, poses, reference, odometry = "auto", extrinsics, loss = "none", output;
  double loss_scale_m = 2.0;
};

RobustLoss parse_loss(const std::string& name) {
  if (name == "none") return RobustLoss::kNone;
  if (name == "huber") return RobustLoss::kHuber;
  if (name == "cauchy") return RobustLoss::kCauchy;
  throw InputError("--loss: expected 'none', 'huber' or 'cauchy', found '" + name + "'");
}

void print_report(const GroundTruthResult& r, const std::string& output) {
  const WorldFrame& w = r.world;
  const AlignmentResult& a = r.alignment;
  std::printf("world frame     %s (UTM %s, origin N %.3f E %.3f D %.3f)\n", w.source.c_str(), w.utm_zone.c_str(),
              w.origin_ned.x(), w.origin_ned.y(), w.origin_ned.z());
  std::printf("extrinsics      %s\n", r.extrinsics.source.c_str());
  std::printf("odometry        %s %s (%zu samples, %zu INS rows not INS_SOLUTION_GOOD left out)\n",
              to_string(r.odometry), r.odometry_file.c_str(), r.odometry_samples, r.ins_not_good);
  std::printf("pairs           %zu\n", a.num_pairs);
  std::printf("rmse            %.3f m (initial %.3f m, %s after %d iterations)\n", a.rmse_m, a.initial_rmse_m,
              a.converged ? "converged" : "NOT converged", a.iterations);
  std::printf("T_world_G       x %.3f m  y %.3f m  yaw %.5f rad  z %.3f m\n", a.T_world_G.x, a.T_world_G.y,
              a.T_world_G.yaw, a.z_world_m);
  std::printf("velodyne poses  %zu, path length %.2f m (%zu scans outside the ground truth's time span: no pose)\n",
              r.T_world_velo.size(), path_length(r.T_world_velo), r.scans_outside);
  std::printf("wrote           %s\n", output.c_str());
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
    SourceOptions source_options;
    source_options.format = args->format;
    source_options.poses_tum = args->poses;
    const std::unique_ptr<Source> source = open_source(args->traversal, source_options);
    if (!source->robotcar()) {  // a KITTI or PCD sequence: its own poses are the ground truth
      const SensorTrajectory poses = source->poses();
      std::vector<StampedPose> at_scans;
      for (Timestamp s : source->stamps()) at_scans.push_back({s, poses.T_world_sensor(s)});
      write_tum(args->output, Trajectory(std::move(at_scans), source->dir()));
      std::printf("poses           %s\nsensor poses    %zu (T_world_sensor, z down)\nwrote           %s\n", source->poses_description().c_str(),
                  source->stamps().size(), args->output.c_str());
      return;
    }
    const Traversal traversal(args->traversal);
    const Traversal reference(args->reference.empty() ? args->traversal : args->reference);
    if (!traversal.has_velodyne()) {
      throw InputError(
          located(traversal.velodyne_timestamps_path(), "",
                  "expected the Velodyne scan list (poses are written at its stamps), found no such file"));
    }
    GroundTruthOptions options;
    options.odometry = parse_odometry_source(args->odometry);
    options.extrinsics_dir = args->extrinsics;
    options.alignment.loss = parse_loss(args->loss);
    options.alignment.loss_scale_m = args->loss_scale_m;
    const GroundTruthResult result = align_ground_truth(traversal, reference, options);
    if (!result.alignment.converged)
      throw InputError("align-gt: the Ceres fit did not converge: " + result.alignment.message);
    write_tum(args->output, result.T_world_velo);
    print_report(result, args->output);
  });
}

}  // namespace steadymap::cli
