#pragma once
// Point clouds from a traversal, the way the SDK's build_pointcloud.py does it (but with correct
// interpolation and pose pairing): p_out = T_out_velo(t_scan) · p_sensor for each scan, scans in
// time order, points in file order. Written as PCD or PLY (binary) by the point sinks (point_sink.h).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/traversal.h"

namespace steadymap {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;  ///< m, in the frame named by `frame`
  std::vector<float> intensity;
  std::string frame;  ///< e.g. "world" or "velodyne_left@<stamp>"
  std::size_t size() const { return points.size(); }
};

enum class CloudPoses { kGroundTruth, kIns };  ///< "gt": aligned radar GT + extrinsics; "ins": INS + extrinsics
enum class CloudFrame { kSensor, kWorld };     ///< sensor: the first scan's Velodyne frame (z down)
CloudPoses parse_cloud_poses(const std::string& name);  ///< "gt" | "ins"
CloudFrame parse_cloud_frame(const std::string& name);  ///< "sensor" | "world"

struct CloudOptions {
  Timestamp from_us = 0;  ///< first scan stamp, inclusive (0: the first scan)
  Timestamp to_us = 0;    ///< last scan stamp, inclusive (0: the last scan)
  CloudPoses poses = CloudPoses::kGroundTruth;
  CloudFrame frame = CloudFrame::kWorld;
  GroundTruthOptions ground_truth;    ///< odometry source, extrinsics, alignment (for "gt")
  Timestamp ins_max_gap_us = 200000;  ///< µs, largest gap between the INS poses around a scan
};

/// Concatenates the scans in [from, to]. T_world_velo(t) comes from `poses`; world = the frame of
/// `reference` (see ground_truth.h). frame = sensor expresses everything in the first scan's frame:
/// a single scan is then copied exactly (no poses needed, file order kept), and with poses = gt the
/// relative placement comes from the chained ground truth alone (no UTM odometry needed). Throws
/// InputError when no scan lies in [from, to] or poses are missing.
PointCloud build_point_cloud(const Traversal& traversal, const Traversal& reference, const CloudOptions& options);
class Source;
/// The same for any sequence (source.h): a RobotCar traversal as above (world = its own), a KITTI
/// or PCD sequence with its own poses (world = theirs, z down), sensor frame = the first scan's.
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
