#pragma once
// pcl::NormalDistributionsTransform behind a PCL-free interface, so that only
// bench_localization_pcl.cc pays PCL's compile time.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace steadymap::bench {

/// Settings as Autoware's NDT scan matcher uses them (CONVENTIONS §4).
struct PclNdtSettings {
  double resolution = 2.0;     ///< NDT voxel [m].
  double step_size = 0.1;      ///< More-Thuente line search step [m].
  double epsilon = 0.01;       ///< Transformation change to stop at.
  int max_iterations = 30;
  double source_leaf = 1.0;    ///< Voxel-grid filter of the scan before aligning [m].
};

class PclNdt {
 public:
  /// target_world: the map's points (world frame).
  PclNdt(const std::vector<Eigen::Vector3f>& target_world, const PclNdtSettings& settings);
  ~PclNdt();
  /// T_world_vehicle aligning the scan (vehicle frame) to the target, starting from the guess.
  Eigen::Isometry3d align(const std::vector<Eigen::Vector3f>& scan_vehicle, const Eigen::Isometry3d& guess);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace steadymap::bench
