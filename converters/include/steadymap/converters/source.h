#pragma once
// A lidar sequence, whatever its folder layout: the one interface the jobs (build, localize, cloud,
// align-gt) read scans, labels and poses through. Three readers (CONVENTIONS §1.1, §2.2, §2.3):
//   robotcar  the Oxford Radar RobotCar folder (traversal.h); poses come from the pipeline's
//             ground-truth alignment (radar GT + INS/GPS) or the simulator's truth, odometry from
//             gps/ins.csv: this source itself has no sensor poses.
//   kitti     a (Semantic)KITTI sequence: velodyne/NNNNNN.bin (float32 x y z intensity,
//             interleaved), optional labels/NNNNNN.label, times.txt (s; without it 0.1 s apart), poses.txt (camera 0
//             frame, 12 floats a line) with calib.txt (Tr); T_world_lidar = inv(Tr)·P·Tr.
//   pcd       a folder of PCD scans (PCL's reader: ascii, binary, binary_compressed; fields x y z,
//             optional intensity and label), poses from each file's VIEWPOINT or a TUM file.
// Frames: every reader returns points in the project's sensor frame (x forward, y right, z DOWN)
// and poses T_world_sensor in a z-down world. KITTI and PCD scans are z up (x forward, y left):
// the reader converts them once with F = diag(1, −1, −1) (a rotation of π about x):
//   p_sensor = F·p_kitti,   T_world_sensor = F·T_kworld_klidar·F   (F = F⁻¹).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/sensor_trajectory.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

enum class SourceFormat { kRobotCar, kKitti, kPcd };
const char* to_string(SourceFormat format);
/// "robotcar" | "kitti" | "pcd"; InputError otherwise ("auto" and "" are not formats: see SourceOptions).
SourceFormat parse_source_format(const std::string& name);

struct SourceOptions {
  /// "" or "auto": detected from the folder layout (detect_source_format); else robotcar|kitti|pcd.
  std::string format;
  /// kitti, pcd: the sensor poses from this TUM file (stamp x y z qx qy qz qw, T_world_lidar in the
  /// source's own z-up frames, like VIEWPOINT and poses.txt) instead of VIEWPOINT / poses.txt.
  /// pcd: one pose per scan, in scan order, its stamps become the scan stamps; kitti: a trajectory
  /// interpolated at the times.txt stamps.
  std::string poses_tum;
  /// kitti and pcd without times.txt (and pcd without TUM poses): scan i is stamped i · scan_period_s [s].
  double scan_period_s = 0.1;
};

/// F = diag(1, −1, −1): z-up sensor/world axes (KITTI, PCD) ↔ the project's z-down axes.
Eigen::Isometry3d z_up_to_z_down();

class Source {
 public:
  virtual ~Source() = default;
  virtual SourceFormat format() const = 0;
  const std::string& dir() const { return dir_; }
  /// The folder's name, e.g. "00" or "2019-01-10-14-36-48-radar-oxford-10k".
  std::string name() const;
  /// Scan stamps [µs], strictly increasing, in scan order.
  virtual const std::vector<Timestamp>& stamps() const = 0;
  /// The scan at `stamp` (one of stamps()), points in the sensor frame (z down), stamp_us = stamp.
  virtual VelodyneScan read_scan(Timestamp stamp) const = 0;
  /// The scan file (for messages).
  virtual std::string scan_path(Timestamp stamp) const = 0;

  /// Labels the source carries: robotcar velodyne_left_labels/<stamp>.label, kitti
  /// labels/NNNNNN.label, pcd a `label` field. The file that holds them (for messages).
  virtual std::string labels_path(Timestamp stamp) const = 0;
  virtual bool has_labels(Timestamp stamp) const = 0;
  /// Throws InputError (file, reason) when missing or when the count differs from point_count.
  virtual std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t point_count) const = 0;
  /// Name of the scan's file in a --labels DIR folder: "<stamp>.label" (robotcar), the scan's
  /// stem + ".label" (kitti, pcd).
  virtual std::string label_file_name(Timestamp stamp) const = 0;

  /// Whether the source itself holds sensor poses (kitti, pcd: yes; robotcar: no, the pipeline
  /// aligns its ground truth).
  virtual bool has_poses() const { return false; }
  /// T_world_sensor(t) (sensor frame z down, world z down); InputError when !has_poses().
  virtual SensorTrajectory poses() const;
  /// Where the poses come from, in words.
  virtual std::string poses_description() const { return ""; }
  /// True when the scans are already motion compensated, one pose per scan at its stamp (kitti,
  /// pcd). RobotCar sweeps are not (sweep.h).
  virtual bool motion_compensated() const { return false; }
  /// The RobotCar traversal behind a robotcar source, else nullptr.
  virtual const Traversal* robotcar() const { return nullptr; }

  /// Index of `stamp` in stamps(); InputError naming the folder when it is not a scan stamp.
  std::size_t index_of(Timestamp stamp) const;

 protected:
  explicit Source(std::string dir);

 private:
  std::string dir_;
};

/// The layout of `dir`: robotcar (velodyne_left.timestamps or velodyne_left/), kitti (velodyne/
/// with .bin files), pcd (*.pcd in dir or in dir/pcd). InputError naming the folder and what was
/// looked for when none matches.
SourceFormat detect_source_format(const std::string& dir);
/// Opens `dir` as options.format (or the detected layout).
std::unique_ptr<Source> open_source(const std::string& dir, const SourceOptions& options = {});
/// Opens a robotcar source explicitly over a traversal folder.
std::unique_ptr<Source> open_robotcar_source(const std::string& dir);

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
