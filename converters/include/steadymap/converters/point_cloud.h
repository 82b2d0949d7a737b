#pragma once
// Point clouds from a traversal, the way the SDK's build_pointcloud.py does it (but with correct
// interpolation and pose pairing): p_out = T_out_velo(t_scan) · p_sensor for each scan, scans in
// time order, points in file order. Written as PCD or PLY (binary) by the point sinks (point_sink.h).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/converters/source.h"

namespace steadymap {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;  ///< m, in the frame named by `frame`
  std::vector<float> intensity;
  std::string frame;  ///< e.g. "world" or "velodyne_left@<stamp>"
  std::size_t size() const { return points.size(); }
};

enum class CloudFrame { kSensor, kWorld };     ///< sensor: the first scan's frame (z down)
CloudFrame parse_cloud_frame(const std::string& name);  ///< "sensor" | "world"

struct CloudOptions {
  Timestamp from_us = 0;  ///< first scan stamp, inclusive (0: the first scan)
  Timestamp to_us = 0;    ///< last scan stamp, inclusive (0: the last scan)
  CloudFrame frame = CloudFrame::kWorld;
  /// The source's poses asked for: gt or ins, the world, alignment and extrinsics (source.h).
  PoseOptions poses;
  Timestamp ins_max_gap_us = 200000;  ///< µs, largest gap between the INS poses around a scan
};

/// Concatenates the scans in [from, to] of any sequence (source.h), each placed with the source's
/// poses T_world_sensor (options.poses) at its stamp. frame = sensor expresses everything in the
/// first scan's frame: a single scan is then copied exactly (no poses needed, file order kept),
/// and only the scans' relative placement is asked of the source (RobotCar: the chained ground
/// truth, no UTM odometry needed). Throws InputError when no scan lies in [from, to], a scan has
/// no pose, or the poses are missing.
PointCloud build_point_cloud(const Source& source, const CloudOptions& options);
/// The placement step alone: p_out = T_out_velo[i] · p of scan i.
void append_scan(const VelodyneScan& scan, const Eigen::Isometry3d& T_out_velo, bool exact_copy, PointCloud* cloud);

/// Writes x y z intensity (float32) as binary PCD (make_pcd_sink, point_sink.h), atomically.
void write_pcd(const std::string& path, const PointCloud& cloud);
/// Writes x y z intensity (float32) as binary little-endian PLY (make_ply_sink), atomically; the
/// header's comment names the frame.
void write_ply(const std::string& path, const PointCloud& cloud);
/// Chooses the writer by extension (.pcd or .ply); another extension is an InputError.
void write_point_cloud(const std::string& path, const PointCloud& cloud);
/// Reads a PLY written by write_ply (x y z intensity float32, binary little-endian) back.
PointCloud read_ply(const std::string& path);

}  // namespace steadymap
