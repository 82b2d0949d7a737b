// The only PCL translation unit of the localisation benchmark.
#include "bench_localization_pcl.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/ndt.h>

namespace steadymap::bench {

struct PclNdt::Impl {
  PclNdtSettings settings;
  pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ> ndt;
};

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_cloud(const std::vector<Eigen::Vector3f>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return cloud;
}

}  // namespace

PclNdt::PclNdt(const std::vector<Eigen::Vector3f>& target_world, const PclNdtSettings& settings)
    : impl_(new Impl{settings, {}}) {
  impl_->ndt.setResolution(static_cast<float>(settings.resolution));
  impl_->ndt.setStepSize(settings.step_size);
  impl_->ndt.setTransformationEpsilon(settings.epsilon);
  impl_->ndt.setMaximumIterations(settings.max_iterations);
  impl_->ndt.setInputTarget(to_cloud(target_world));
}

PclNdt::~PclNdt() = default;

Eigen::Isometry3d PclNdt::align(const std::vector<Eigen::Vector3f>& scan_vehicle, const Eigen::Isometry3d& guess) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr filtered(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  const float leaf = static_cast<float>(impl_->settings.source_leaf);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(to_cloud(scan_vehicle));
  grid.filter(*filtered);
  impl_->ndt.setInputSource(filtered);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  impl_->ndt.align(aligned, guess.matrix().cast<float>());
  Eigen::Isometry3d T(impl_->ndt.getFinalTransformation().cast<double>());
  return T;
}

}  // namespace steadymap::bench
