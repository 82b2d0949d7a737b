#include "steadymap/converters/point_cloud.h"

#include <algorithm>
#include <limits>

#include "steadymap/converters/ins_poses.h"
#include "steadymap/converters/point_sink.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

std::vector<Timestamp> scans_in_range(const Traversal& traversal, const CloudOptions& o) {
  const std::vector<Timestamp>& all = traversal.velodyne_stamps();
  const Timestamp from = o.from_us != 0 ? o.from_us : all.front();
  const Timestamp to = o.to_us != 0 ? o.to_us : all.back();
  std::vector<Timestamp> stamps = traversal.velodyne_stamps_between(from, to);
  if (stamps.empty()) {
    throw InputError(located(traversal.velodyne_timestamps_path(), "",
                             "expected at least one scan stamp in [" + std::to_string(from) + ", " +
                                 std::to_string(to) + "], found none (scans span " + std::to_string(all.front()) +
                                 " … " + std::to_string(all.back()) + ")"));
  }
  return stamps;
}

/// T_world_velo at the stamps, from the ground truth or the INS (for frame = sensor, any world will do).
Trajectory world_poses(const Traversal& traversal, const Traversal& reference, const CloudOptions& o,
                       const std::vector<Timestamp>& stamps) {
  if (o.poses == CloudPoses::kGroundTruth && o.frame == CloudFrame::kSensor) {
    // Relative placement only: the chained ground truth (frame G) serves, no alignment needed.
    const Extrinsics extrinsics = load_extrinsics(traversal.dir(), o.ground_truth.extrinsics_dir);
    return velodyne_trajectory(chain_radar_odometry(traversal.read_radar_odometry()), extrinsics.T_radar_velo(),
                               stamps);
  }
  if (o.poses == CloudPoses::kGroundTruth) {
    const GroundTruthResult gt = align_ground_truth(traversal, reference, o.ground_truth);
    return velodyne_trajectory(gt.T_world_radar, gt.extrinsics.T_radar_velo(), stamps);
  }
  const WorldFrame world = world_frame_of(reference);
  const Extrinsics extrinsics = load_extrinsics(traversal.dir(), o.ground_truth.extrinsics_dir);
  const Trajectory T_world_ins = ins_trajectory(traversal.read_ins(), world);
  return ins_velodyne_trajectory(T_world_ins, extrinsics.T_ins_velo(), stamps, o.ins_max_gap_us);
}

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

CloudPoses parse_cloud_poses(const std::string& name) {
  if (name == "gt") return CloudPoses::kGroundTruth;
  if (name == "ins") return CloudPoses::kIns;
  throw InputError("cloud poses: expected 'gt' or 'ins', found " + quote_input(name));
}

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

PointCloud build_point_cloud(const Traversal& traversal, const Traversal& reference, const CloudOptions& options) {
  const std::vector<Timestamp> stamps = scans_in_range(traversal, options);
  const bool single_sensor = options.frame == CloudFrame::kSensor && stamps.size() == 1;
  const Trajectory T_world_velo = single_sensor ? Trajectory() : world_poses(traversal, reference, options, stamps);
  return place_scans(stamps, T_world_velo, options, "velodyne_left", [&](Timestamp t) { return traversal.read_scan(t); });
}

PointCloud build_point_cloud(const Source& source, const CloudOptions& options) {
  if (const Traversal* t = source.robotcar()) return build_point_cloud(*t, *t, options);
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
    const SensorTrajectory poses = source.poses();
    std::vector<StampedPose> p;
    for (Timestamp s : stamps) p.push_back({s, poses.T_world_sensor(s)});
    T_world_velo = Trajectory(std::move(p), source.dir());
  }
  return place_scans(stamps, T_world_velo, options, "sensor", [&](Timestamp t) { return source.read_scan(t); });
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
