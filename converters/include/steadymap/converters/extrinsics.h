#pragma once
// RobotCar SDK extrinsics (CONVENTIONS §1.6): one line "x y z roll pitch yaw" per sensor = the
// sensor's pose in the stereo (vehicle) frame, x forward, y right, z down:
// p_stereo = se3(values) · p_sensor.
#include <string>

#include <Eigen/Geometry>

namespace steadymap {

/// Reads one extrinsics file as T_stereo_sensor. Throws InputError (file, expected, found) on a
/// missing file, not exactly six finite numbers, or angles outside [−2π, 2π].
Eigen::Isometry3d read_extrinsics(const std::string& file);

/// The calibrations steadymap needs; every T_stereo_* maps sensor points into the stereo frame.
struct Extrinsics {
  Eigen::Isometry3d T_stereo_velo_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_stereo_ins = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_stereo_radar = Eigen::Isometry3d::Identity();
  std::string source;  ///< where they came from: a folder, or "built-in SDK values"

  /// inv(T_stereo_ins) · T_stereo_velo_left: Velodyne points into the INS frame.
  Eigen::Isometry3d T_ins_velo() const;
  /// inv(T_stereo_radar) · T_stereo_velo_left: Velodyne points into the radar frame.
  Eigen::Isometry3d T_radar_velo() const;
  /// inv(T_stereo_ins) · T_stereo_radar: radar points into the INS frame.
  Eigen::Isometry3d T_ins_radar() const;
};

/// The SDK values (extrinsics/velodyne_left.txt, ins.txt, radar.txt), built in.
Extrinsics sdk_extrinsics();
/// velodyne_left.txt, ins.txt and radar.txt from one folder; a missing file is an error.
Extrinsics read_extrinsics_dir(const std::string& dir);
/// Lookup order: `extrinsics_dir_or_empty` if not empty (must exist), else
/// <traversal_dir>/extrinsics/ if it exists, else sdk_extrinsics().
Extrinsics load_extrinsics(const std::string& traversal_dir, const std::string& extrinsics_dir_or_empty);

}  // namespace steadymap
