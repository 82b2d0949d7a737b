#include "steadymap/converters/point_cloud.h"

#include <algorithm>
#include <limits>

#include "steadymap/converters/point_sink.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

/// The rows of write_pcd / write_ply: x y z intensity, float32.
void write_rows(const PointCloud& cloud, PointSink* sink) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double row[4] = {cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z(), cloud.intensity[i]};
    sink->add(row);
  }
  sink->finish();
}

std::vector<PointField> point_cloud_fields() {
  using T = PointFieldType;
  return {{"x", T::kFloat32}, {"y", T::kFloat32}, {"z", T::kFloat32}, {"intensity", T::kFloat32}};
}

}  // namespace

CloudFrame parse_cloud_frame(const std::string& name) {
  if (name == "sensor") return CloudFrame::kSensor;
  if (name == "world") return CloudFrame::kWorld;
  throw InputError("cloud frame: expected 'sensor' or 'world', found " + quote_input(name));
}

void append_scan(const VelodyneScan& scan, const Eigen::Isometry3d& T_out_velo, bool exact_copy, PointCloud* cloud) {
  cloud->points.reserve(cloud->points.size() + scan.size());
  const Eigen::Matrix3d R = T_out_velo.linear();
  const Eigen::Vector3d t = T_out_velo.translation();
  for (const Eigen::Vector3f& p : scan.points_sensor) {
    cloud->points.push_back(exact_copy ? p : (R * p.cast<double>() + t).cast<float>());
  }
  cloud->intensity.insert(cloud->intensity.end(), scan.intensity.begin(), scan.intensity.end());
}

namespace {

/// The scans at `stamps` placed with T_world_velo (empty: a single scan in its own frame).
PointCloud place_scans(const std::vector<Timestamp>& stamps, const Trajectory& T_world_velo, const CloudOptions& options,
                       const std::string& sensor_name, const std::function<VelodyneScan(Timestamp)>& read_scan) {
  const bool single_sensor = T_world_velo.empty();
  PointCloud cloud;
  cloud.frame = options.frame == CloudFrame::kWorld ? "world" : sensor_name + "@" + std::to_string(stamps.front());
  const Eigen::Isometry3d T_out_world =
      options.frame == CloudFrame::kWorld
          ? Eigen::Isometry3d::Identity()
          : (single_sensor ? Eigen::Isometry3d::Identity() : T_world_velo.poses().front().T_world_body.inverse());
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const bool same_frame = options.frame == CloudFrame::kSensor && i == 0;  // identity: copy exactly
    const Eigen::Isometry3d T_out_velo =
        same_frame ? Eigen::Isometry3d::Identity() : T_out_world * T_world_velo.poses()[i].T_world_body;
    append_scan(read_scan(stamps[i]), T_out_velo, same_frame, &cloud);
  }
  return cloud;
}

}  // namespace

PointCloud build_point_cloud(const Source& source, const CloudOptions& options) {
  const std::vector<Timestamp>& all = source.stamps();
  const Timestamp from = options.from_us != 0 ? options.from_us : all.front();
  const Timestamp to = options.to_us != 0 ? options.to_us : all.back();
  const std::vector<Timestamp> stamps(std::lower_bound(all.begin(), all.end(), from), std::upper_bound(all.begin(), all.end(), to));
  if (stamps.empty()) {
    throw InputError(located(source.dir(), "", "expected at least one scan stamp in [" + std::to_string(from) + ", " + std::to_string(to) +
                                                   "], found none (scans span " + std::to_string(all.front()) + " … " + std::to_string(all.back()) + ")"));
  }
  Trajectory T_world_velo;
  if (!(options.frame == CloudFrame::kSensor && stamps.size() == 1)) {
    PoseOptions poses = options.poses;
    poses.relative_only = options.frame == CloudFrame::kSensor;
    if (poses.poses == PoseSource::kIns) poses.max_gap_us = options.ins_max_gap_us;
    T_world_velo = source.ground_truth(poses).at(stamps);
  }
  return place_scans(stamps, T_world_velo, options, source.sensor_frame(), [&](Timestamp t) { return source.read_scan(t); });
}

void write_pcd(const std::string& path, const PointCloud& cloud) {
  if (cloud.intensity.size() != cloud.size()) throw InputError(located(path, "", "expected one intensity per point"));
  if (cloud.size() == 0) throw InputError(located(path, "", "expected at least one point to write"));
  if (cloud.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError(located(path, "", "expected fewer than 2^31 points for a PCD file"));
  }
  write_rows(cloud, make_pcd_sink(path, point_cloud_fields()).get());
}

void write_ply(const std::string& path, const PointCloud& cloud) {
  if (cloud.intensity.size() != cloud.size()) throw InputError(located(path, "", "expected one intensity per point"));
  const std::string frame = cloud.frame.empty() ? "unknown" : cloud.frame;
  write_rows(cloud, make_ply_sink(path, point_cloud_fields(), {"steadymap point cloud, frame " + frame}).get());
}

void write_point_cloud(const std::string& path, const PointCloud& cloud) {
  const auto ends_with = [&](const std::string& ext) {
    return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (ends_with(".pcd")) return write_pcd(path, cloud);
  if (ends_with(".ply")) return write_ply(path, cloud);
  throw InputError(located(path, "", "expected an output file ending in .pcd or .ply"));
}

}  // namespace steadymap
