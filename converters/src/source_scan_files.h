#pragma once
// What the readers of scan-file folders (kitti, pcd) share: the folder listing, the z-up → z-down
// conversion of points and poses (source.h), and their own poses as the ground truth.
#include <string>
#include <vector>

#include <filesystem>

#include "steadymap/converters/source.h"

namespace steadymap::detail {

/// The files of `dir` ending in `ext`, sorted by (length, name) so that unpadded numbers sort too.
std::vector<std::string> files_with_extension(const std::filesystem::path& dir, const std::string& ext);
/// A trajectory in the project's frames from z-up T_world_lidar poses.
Trajectory to_z_down(const std::vector<Timestamp>& stamps, const std::vector<Eigen::Isometry3d>& T_z_up, const std::string& source);
/// A z-up scan (x forward, y left, z up) as a scan in the project's sensor frame: (x, −y, −z).
VelodyneScan z_up_scan(Timestamp stamp, std::vector<Eigen::Vector3f> points, std::vector<float> intensity);
/// Scan i stamped i · period [s] (a folder without times.txt).
std::vector<Timestamp> evenly_spaced(std::size_t count, double period_s);
/// Refuses a PoseOptions::poses other than gt for a source whose only poses are its own.
void refuse_other_poses(const Source& source, const PoseOptions& options);

/// A folder of scan files: stamps, files and z-up poses converted to z down.
class ScanFileSource : public Source {
 public:
  using Source::Source;
  const std::vector<Timestamp>& stamps() const override { return stamps_; }
  std::string scan_path(Timestamp stamp) const override { return scans_[index_of(stamp)]; }
  std::string label_file_name(Timestamp stamp) const override {
    return std::filesystem::path(scan_path(stamp)).stem().string() + ".label";
  }
  bool has_poses() const override { return has_poses_; }
  SourcePoses ground_truth(const PoseOptions& options) const override;
  bool motion_compensated() const override { return true; }

 protected:
  std::vector<std::string> scans_;
  std::vector<Timestamp> stamps_;
  SensorTrajectory poses_;
  bool has_poses_ = false;
  std::string poses_name_, poses_used_;
};

}  // namespace steadymap::detail
