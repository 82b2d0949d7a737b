#pragma once
// The ground-truth pipeline behind `steadymap align-gt`: world frame from a reference traversal,
// UTM odometry of the traversal in that frame, Ceres SE(2) alignment of the chained radar ground
// truth, and the Velodyne poses T_world_velo at the scan stamps.
//
// World frame: the first INS_SOLUTION_GOOD pose of the reference traversal's gps/ins.csv (paper
// eq. 3). A reference without ins.csv uses its first GPS fix: origin at that fix, axes parallel
// to UTM north-east-down (yaw 0).
// Odometry positions compared with the radar ground truth: INS → the radar origin
// T_world_ins(t) · T_ins_radar (GOOD rows only); GPS → the fix itself (antenna lever arm unknown).
#include <string>

#include "steadymap/converters/extrinsics.h"
#include "steadymap/converters/gt_alignment.h"
#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/source.h"
#include "steadymap/converters/traversal.h"

namespace steadymap {

struct GroundTruthResult {
  WorldFrame world;
  Extrinsics extrinsics;
  PoseSource odometry = PoseSource::kAuto;  ///< the UTM odometry aligned to: kIns or kGps (never kAuto)
  std::string odometry_file;
  std::size_t odometry_samples = 0;  ///< positions available for matching
  std::size_t ins_not_good = 0;      ///< INS rows left out (status not INS_SOLUTION_GOOD)
  AlignmentResult alignment;
  Trajectory T_world_radar;  ///< at the ground-truth stamps
  Trajectory T_world_velo;   ///< at the Velodyne scan stamps (empty without velodyne_left.timestamps)
  std::size_t scans_outside = 0;  ///< scan stamps outside the ground truth's time span: no pose
};

/// The world frame defined by a reference traversal (see above).
WorldFrame world_frame_of(const Traversal& reference);
/// The odometry positions of `traversal` in `world` (see above); not_good receives the count of
/// INS rows left out (0 for GPS).
std::vector<StampedPosition> odometry_positions(const Traversal& traversal, PoseSource source,
                                                const WorldFrame& world, const Extrinsics& extrinsics,
                                                std::size_t* not_good);
/// The planar ground truth made 3-D with the INS: x, y and yaw from T_world_radar_planar (SE(2):
/// z, roll, pitch are 0 in gt/radar_odometry.csv), z, roll and pitch from T_world_ins(t) ·
/// T_ins_radar at the same stamp (clamped to the INS span). Without this a map built on a road
/// that climbs puts its cells at the wrong height for a localiser that takes z from the INS.
Trajectory with_ins_elevation(const Trajectory& T_world_radar_planar, const Trajectory& T_world_ins,
                              const Eigen::Isometry3d& T_ins_radar);

/// Runs the whole pipeline in `world` with options.align_to (auto, ins or gps), options.extrinsics_dir
/// and options.alignment (with_ins_elevation when the odometry is the INS): the RobotCar source's
/// ground truth (source_robotcar.cc). Scans outside the ground truth's time span get no pose
/// (counted in scans_outside). Throws InputError on missing or bad files, too few pairs, or no scan
/// within the span.
GroundTruthResult align_ground_truth(const Traversal& traversal, const WorldFrame& world, const PoseOptions& options);

/// T_world_velo(t) = T_world_ins(t) · T_ins_velo at each stamp, with the bracketing INS poses at
/// most max_gap_us apart. Throws InputError naming the stamp otherwise.
Trajectory ins_velodyne_trajectory(const Trajectory& T_world_ins, const Eigen::Isometry3d& T_ins_velo,
                                   const std::vector<Timestamp>& stamps, Timestamp max_gap_us);

}  // namespace steadymap
