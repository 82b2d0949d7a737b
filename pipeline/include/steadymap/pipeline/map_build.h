#pragma once
// `steadymap build`: traversals in, one NDT-OM archive out (paper §V-D).
// For every traversal: ground-truth Velodyne poses (the converters' align-gt pipeline: radar
// ground truth aligned to the UTM odometry in the world frame of the first traversal), every scan
// read, its points deskewed and classified by the partition f_d, the points of δm fused and every
// ray carved (NdtOmBuilder). Submaps that no later scan can reach are streamed to the archive
// writer as soon as they are final, so memory stays bounded on long traversals. Checkpoints every
// N scans allow a killed build to resume and produce the same archive, cell by cell.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "steadymap/converters/source.h"
#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/pipeline/labels.h"
#include "steadymap/pipeline/mapper_config.h"

namespace steadymap {

struct BuildOptions {
  std::vector<std::string> traversals;      ///< Traversal folders; the first defines the world frame,
  /// unless world_traversal is set: the traversal whose first INS pose defines the world frame W
  /// (paper eq. 3), so that maps of several traversals of one data set share W with its truth.
  std::string world_traversal;
  std::string output;                       ///< Archive path (.h5).
  ClassSet map_classes = ClassSet::all();   ///< δm. Anything but S,E,D needs a label for every scan.
  LabelSelection labels;                    ///< --labels: the traversals' labels if present, else auto (labels.h).
  SourceOptions source;                     ///< --format and a pcd/kitti --poses FILE.tum (source.h).
  PoseSource poses = PoseSource::kGroundTruth;  ///< --poses gt or truth (pose_source.h)
  std::string extrinsics_dir;               ///< Empty: <traversal>/extrinsics, else the SDK values.
  MapperConfig config;
  std::string checkpoint_dir;               ///< Empty: "<output>.checkpoint".
  std::uint64_t checkpoint_every = 0;       ///< Scans between checkpoints; 0 = none.
  bool resume = false;                      ///< Continue from the checkpoint folder (none yet: start at scan 0).
  std::uint64_t max_scans = 0;              ///< Stop after this many scans per traversal (0 = all); for tests.
  std::string command_line;                 ///< Recorded in the archive's provenance.
};

struct BuildProgress {
  std::uint64_t scans_done = 0, scans_total = 0;
  double seconds = 0.0;        ///< Since start (or resume).
  double scans_per_second = 0.0;
  double eta_seconds = 0.0;
  std::size_t cells_in_memory = 0;
  std::size_t submaps_written = 0;
};

struct BuildSummary {
  std::string output;
  std::uint64_t scans = 0;              ///< Scans put into the map.
  std::uint64_t scans_without_pose = 0; ///< Scans outside the ground truth's time span (not used).
  std::uint64_t points = 0, points_fused = 0;
  std::size_t submaps = 0, cells = 0;
  double seconds = 0.0;
  double scans_per_second = 0.0;
  double peak_rss_mb = 0.0;             ///< VmHWM of the process.
  std::string poses_used;               ///< Which pose source, in words.
  bool resumed = false;                 ///< Continued from a checkpoint.
};

using ProgressFn = std::function<void(const BuildProgress&)>;

/// Runs the build. Throws InputError on bad inputs (missing traversals, poses, labels needed by
/// δm, a checkpoint from another build, ...). `progress` is called about once a second.
BuildSummary build_map(const BuildOptions& options, const ProgressFn& progress = {});


/// Peak resident set size of this process so far (VmHWM of /proc/self/status) [MB]; 0 if unknown.
double peak_rss_mb();

}  // namespace steadymap
