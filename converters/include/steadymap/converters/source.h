#pragma once
// A lidar sequence, whatever its layout: the one interface the jobs (build, localize, cloud,
// align-gt, the experiment) read scans, labels, poses and odometry through. Each layout is one
// reader file behind the registry (source_formats()), which also detects layouts and writes the
// --format help (CONVENTIONS §1.1, §2.2, §2.3):
//   robotcar  the Oxford Radar RobotCar folder (traversal.h, source_robotcar.cc): poses from the
//             radar ground truth aligned to its INS/GPS (Ceres SE(2)), the simulator's truth or
//             the INS; odometry from gps/ins.csv; placed in a reference traversal's UTM world.
//   kitti     a (Semantic)KITTI sequence (source_kitti.cc): velodyne/NNNNNN.bin, optional
//             labels/NNNNNN.label, times.txt, poses.txt with calib.txt (T_world_lidar = inv(Tr)·P·Tr).
//   pcd       a folder of PCD scans (source_pcd.cc), poses from each file's VIEWPOINT or a TUM file.
// Frames: every reader returns points in the project's sensor frame (x forward, y right, z DOWN)
// and poses T_world_sensor in a z-down world. KITTI and PCD scans are z up (x forward, y left):
// the reader converts them once with F = diag(1, −1, −1) (a rotation of π about x):
//   p_sensor = F·p_kitti,   T_world_sensor = F·T_kworld_klidar·F   (F = F⁻¹).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/gt_alignment.h"
#include "steadymap/converters/pose_source.h"
#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

struct SourceOptions {
  /// "" or "auto": detected from the layout (detect_source_format); else a registered format's name.
  std::string format;
  /// kitti, pcd: the sensor poses from this TUM file (stamp x y z qx qy qz qw, T_world_lidar in the
  /// source's own z-up frames, like VIEWPOINT and poses.txt) instead of VIEWPOINT / poses.txt.
  /// pcd: one pose per scan, in scan order, its stamps become the scan stamps; kitti: a trajectory
  /// interpolated at the times.txt stamps.
  std::string poses_tum;
  /// kitti and pcd without times.txt (and pcd without TUM poses): scan i is stamped i · scan_period_s [s].
  double scan_period_s = 0.1;
  /// mcap: the sensor_msgs/msg/PointCloud2 topic of the scans; empty: the bag's only one.
  std::string cloud_topic;
  /// mcap: the poses from this nav_msgs/msg/Odometry topic, or "tf" (/tf + /tf_static); empty: the
  /// bag's only Odometry topic, else tf.
  std::string poses_topic;
  /// mcap: the odometry (localize, the dynamic filter) from this topic or "tf"; empty: the poses'.
  std::string odometry_topic;
  /// mcap with tf: the fixed frame, the parent of the lidar's moving frame; empty: whatever it is.
  std::string fixed_frame;
};

/// What a source's poses (ground_truth) and odometry are asked with.
struct PoseOptions {
  /// gt: the source's reference poses; truth: the simulator's (RobotCar layout); ins: the INS
  /// (RobotCar). A source refuses a choice it does not hold, naming it.
  PoseSource poses = PoseSource::kGroundTruth;
  /// The world frame of a georeferenced source's poses and odometry (RobotCar: a reference
  /// traversal's world_frame(), or a map's georeference); unset: the source's own world_frame().
  /// Sources that are not georeferenced (kitti, pcd) keep their poses' own frame.
  std::optional<WorldFrame> world;
  /// RobotCar gt: the UTM odometry the ground truth is aligned to: auto, ins or gps.
  PoseSource align_to = PoseSource::kAuto;
  std::string extrinsics_dir;  ///< RobotCar: empty: <traversal>/extrinsics/, else the SDK values
  AlignmentOptions alignment;  ///< RobotCar gt: the Ceres fit
  /// Only the scans' placement relative to each other matters (a cloud in the first scan's frame):
  /// RobotCar's chained ground truth then serves as it is (no alignment, no UTM odometry needed).
  bool relative_only = false;
  /// ins: a scan gets a pose only where the samples around its stamp are at most this far apart
  /// [µs] (0: any gap; cloud --poses ins uses 200000).
  Timestamp max_gap_us = 0;
};

/// A source's poses (or odometry) and where they came from.
struct SourcePoses {
  SensorTrajectory trajectory;  ///< T_world_sensor(t), sensor frame z down, world z down
  std::string name;             ///< short, e.g. "INS", "KITTI poses.txt"
  std::string description;      ///< in words, for summaries and a map's provenance
  std::string sensor = "sensor";  ///< what the poses place, for messages: "velodyne", "sensor"
  /// align-gt's report lines before the pose count (RobotCar: world frame, extrinsics, the fit;
  /// else the description), each ending in '\n'.
  std::string report;
  std::string failure;         ///< non-empty when a fit behind the poses did not converge
  Timestamp max_gap_us = 0;     ///< see PoseOptions::max_gap_us
  /// T_world_sensor at each of `stamps` the trajectory covers (within max_gap_us); the others are
  /// counted in *outside, or, with outside == nullptr, an InputError naming the first. An
  /// InputError also when none is covered.
  Trajectory at(const std::vector<Timestamp>& stamps, std::size_t* outside = nullptr) const;
};

/// F = diag(1, −1, −1): z-up sensor/world axes (KITTI, PCD) ↔ the project's z-down axes.
Eigen::Isometry3d z_up_to_z_down();

class Source {
 public:
  virtual ~Source() = default;
  /// The registered format's name ("robotcar", "kitti", "pcd").
  virtual std::string format() const = 0;
  const std::string& dir() const { return dir_; }
  /// The folder's name, e.g. "00" or "2019-01-10-14-36-48-radar-oxford-10k".
  std::string name() const;
  /// Scan stamps [µs], strictly increasing, in scan order.
  virtual const std::vector<Timestamp>& stamps() const = 0;
  /// The scan at `stamp` (one of stamps()), points in the sensor frame (z down), stamp_us = stamp.
  virtual VelodyneScan read_scan(Timestamp stamp) const = 0;
  /// The scan file (for messages).
  virtual std::string scan_path(Timestamp stamp) const = 0;
  /// The sensor's frame, for a cloud's frame name: "velodyne_left", "sensor".
  virtual std::string sensor_frame() const { return "sensor"; }

  /// Labels the source carries: robotcar velodyne_left_labels/<stamp>.label, kitti
  /// labels/NNNNNN.label, pcd a `label` field. The file that holds them (for messages).
  virtual std::string labels_path(Timestamp stamp) const = 0;
  virtual bool has_labels(Timestamp stamp) const = 0;
  /// Throws InputError (file, reason) when missing or when the count differs from point_count.
  virtual std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t point_count) const = 0;
  /// Name of the scan's file in a --labels DIR folder: "<stamp>.label" (robotcar), the scan's
  /// stem + ".label" (kitti, pcd).
  virtual std::string label_file_name(Timestamp stamp) const = 0;

  /// Whether the source holds sensor poses of its own, ready without a fit (kitti, pcd: yes;
  /// robotcar: no, its ground truth is aligned).
  virtual bool has_poses() const { return false; }
  /// Whether its poses and odometry lie in a UTM world given by a reference (robotcar), so that
  /// PoseOptions::world matters; else they are in their own frame.
  virtual bool georeferenced() const { return false; }
  /// The world frame this source defines as the reference of a data set (robotcar: its first GOOD
  /// INS pose, else first GPS fix, paper eq. 3; others: their poses' own frame, not georeferenced).
  virtual WorldFrame world_frame() const;
  /// The sensor poses asked for (options.poses). InputError naming the source and the choice when
  /// it holds none of that kind, or on bad files.
  virtual SourcePoses ground_truth(const PoseOptions& options) const = 0;
  /// Whether the source records its own odometry (robotcar: gps/ins.csv).
  virtual bool has_odometry() const { return false; }
  /// The odometry T_world_sensor(t) in options.world (robotcar: the INS, T_world_ins · T_ins_velo);
  /// InputError when !has_odometry().
  virtual SourcePoses odometry(const PoseOptions& options) const;
  /// True when the scans are already motion compensated, one pose per scan at its stamp (kitti,
  /// pcd). RobotCar sweeps are not (sweep.h).
  virtual bool motion_compensated() const { return false; }

  /// Index of `stamp` in stamps(); InputError naming the folder when it is not a scan stamp.
  std::size_t index_of(Timestamp stamp) const;

 protected:
  explicit Source(std::string dir);

 private:
  std::string dir_;
};

/// One input format: its name, its layout for the --format help and for the message when no
/// layout is detected, whether a path holds it, and its reader.
struct SourceFormat {
  std::string name;       ///< "kitti"
  std::string help;       ///< "kitti (velodyne/*.bin, times.txt, poses.txt + calib.txt)"
  std::string looked_for; ///< "a KITTI sequence (velodyne/*.bin)"
  bool (*detect)(const std::string& path) = nullptr;
  std::unique_ptr<Source> (*open)(const std::string& path, const SourceOptions& options) = nullptr;
};
/// The registered formats, in the order detection tries them (source_formats.cc).
const std::vector<SourceFormat>& source_formats();
/// The registered names, e.g. "robotcar, kitti, pcd or mcap".
std::string source_format_names();
/// The help of --format, from the registry.
std::string source_format_help();
/// The format named `name`, nullptr when none is.
const SourceFormat* find_source_format(const std::string& name);
/// The format named `name`; InputError "--format: expected <source_format_names()>, found 'x'".
const SourceFormat& parse_source_format(const std::string& name);
/// The first registered format whose layout `path` holds; InputError naming the path and what was
/// looked for when none does.
std::string detect_source_format(const std::string& path);
/// Opens `path` as options.format (or the detected layout).
std::unique_ptr<Source> open_source(const std::string& path, const SourceOptions& options = {});

// ---- The readers' pieces, for tests and writers ----

/// calib.txt: the 12 floats of the "Tr:" line as T_cam0_lidar. InputError (file, line, reason),
/// also for a key given twice or a Tr that is not a rigid transform (its 3×3 block a rotation).
Eigen::Isometry3d read_kitti_calib_tr(const std::string& path);
/// poses.txt: one 3×4 row-major matrix per line (T_cam0world_cam0(k)), each a rigid transform.
std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path);
/// times.txt: seconds per line → µs (rounded), strictly increasing.
std::vector<Timestamp> read_kitti_times(const std::string& path);
/// The lidar's poses in the project's frames: F · inv(Tr) · P_k · Tr · F.
std::vector<Eigen::Isometry3d> kitti_lidar_poses(const std::vector<Eigen::Isometry3d>& P, const Eigen::Isometry3d& Tr);
/// One line of poses.txt / calib.txt: the 12 values of T's top 3×4 rows, row-major, %.17g.
std::string kitti_matrix_line(const Eigen::Isometry3d& T);

/// One PCD scan as read by PCL (pcd.cc, the converters' only PCL translation unit).
struct PcdScan {
  std::vector<Eigen::Vector3f> points;  ///< as stored (the file's frame)
  std::vector<float> intensity;         ///< empty without an intensity field
  std::vector<std::uint32_t> labels;    ///< empty without a label field
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();  ///< VIEWPOINT tx ty tz qw qx qy qz (identity without one)
};
/// Reads `path` with pcl::io::loadPCDFile once its header and the size of its body are checked
/// (CONVENTIONS §2.2). InputError (file, line or header field, reason) for an empty or garbage file,
/// a header PCL would take on trust (sizes larger than the file, more points than any scan), short
/// or non-numeric ascii rows, a VIEWPOINT that is not a pose, x, y or z missing or not finite.
PcdScan read_pcd_scan(const std::string& path);
/// The VIEWPOINT of a PCD (the header only) as T_world_sensor in the file's frames; InputError
/// when the file has none (the poses must then come from a TUM file) or it is not a pose.
Eigen::Isometry3d read_pcd_viewpoint(const std::string& path);
/// Whether the PCD header lists a `label` field (the header only).
bool pcd_has_label_field(const std::string& path);
/// Writes x y z [intensity] [label] with VIEWPOINT, as "ascii", "binary" or "binary_compressed"
/// (PCL's writer; for tests and `steadymap` layouts of other sources).
void write_pcd_scan(const std::string& path, const PcdScan& scan, const std::string& encoding);

}  // namespace steadymap
