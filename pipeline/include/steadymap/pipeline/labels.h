#pragma once
// Where the per-point labels of a traversal's scans come from: the one place `build`,
// `partition-score` and `localize` resolve `--labels auto|DIR|none` and read or compute a scan's
// labels (the scan preparer and the localize job's point selector call it).
//   default  the source's labels when it has any (RobotCar velodyne_left_labels/<stamp>.label, KITTI
//            labels/NNNNNN.label, a PCD `label` field: source.h), else auto;
//   auto     the auto labeller (partition/auto_labels.h): SemanticKITTI ids from geometry;
//   DIR      a folder of label files (SemanticKITTI uint32, one per point, in scan order) named
//            <stamp>.label (RobotCar) or after the scan, NNNNNN.label (KITTI, PCD);
//   none     no labels: a static map or a labelled method is refused, as for a traversal without any.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/source.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/partition/auto_labels.h"
#include "steadymap/pipeline/scan_config.h"

namespace steadymap {

/// What the user asked for (`--labels`).
struct LabelSelection {
  enum class Kind { kDefault, kAuto, kDirectory, kNone };
  Kind kind = Kind::kDefault;
  std::string dir;  ///< For kDirectory.
  /// "" → default, "auto", "none", anything else a folder (which must exist: InputError otherwise).
  static LabelSelection parse(const std::string& text);
  /// "default", "auto", "none" or the folder (the checkpoint fingerprint and provenance).
  std::string to_string() const;
};

/// The selection resolved for one traversal's scans.
struct TraversalLabels {
  enum class Kind { kFiles, kAuto, kNone };
  Kind kind = Kind::kNone;
  std::string dir;                    ///< Folder of the label files (kFiles; a pcd source's folder for its label fields).
  /// The source the scans come from: names the label files; kFiles with from_source reads the
  /// source's own labels through it (a PCD's label field, KITTI labels/).
  std::shared_ptr<const Source> source;
  bool from_source = false;
  std::size_t missing = 0;            ///< Scans without a label file (kFiles).
  std::vector<std::string> examples;  ///< The first missing files (at most 3).
  std::string description;            ///< In words, for the archive's provenance.
  /// A label for every scan.
  bool complete() const { return kind == Kind::kAuto || (kind == Kind::kFiles && missing == 0); }
  /// Why not complete: the --labels none choice, or how many files are missing and which, ending
  /// with `need` (what needs them); "" when complete.
  std::string why_incomplete(std::size_t scans, const std::string& need) const;
  /// The file holding the scan's labels: the source's (from_source), else <dir>/<the source's file name>.
  std::string label_path(Timestamp stamp) const;
  /// The labels of one scan from their file or the source; InputError when missing or short.
  std::vector<std::uint32_t> read(Timestamp stamp, std::size_t point_count) const;
};

/// Resolves `selection` for the scans `stamps` of `source` (auto_config: for the description).
TraversalLabels resolve_labels(const LabelSelection& selection, const std::shared_ptr<const Source>& source,
                               const std::vector<Timestamp>& stamps, const AutoLabelConfig& auto_config);
/// The same for a RobotCar traversal.
TraversalLabels resolve_labels(const LabelSelection& selection, const Traversal& traversal, const std::vector<Timestamp>& stamps,
                               const AutoLabelConfig& auto_config);

/// A traversal's scan labels, read from its label files or computed by the auto labeller. The
/// auto labeller sees the scan as the partition does (deskewed points in the sensor frame, the
/// odometry pose), so it must be asked in scan order.
class ScanLabels {
 public:
  ScanLabels(const TraversalLabels& labels, const ScanConfig& config);
  ~ScanLabels();
  /// The labels of the scan at `stamp` with point_count points: from its file, or from the auto
  /// labeller on points_sensor [m, sensor frame] with T_world_sensor (its odometry pose; both are
  /// only read by the auto labeller). Throws InputError for kNone or a missing or short file.
  void read(Timestamp stamp, std::size_t point_count, const std::vector<Eigen::Vector3f>& points_sensor,
            const Eigen::Isometry3d& T_world_sensor, std::vector<std::uint32_t>* out);
  bool is_auto() const { return labeller_ != nullptr; }

 private:
  TraversalLabels labels_;
  std::unique_ptr<AutoLabeller> labeller_;
};

}  // namespace steadymap
