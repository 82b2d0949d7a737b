#pragma once
// The data set an experiment runs on: <data_dir>/preset.json, written by `steadymap simulate` or by
// hand for one's own sequences (docs/CONVENTIONS.md §2.3):
//   {"traversals": [{"name": "00", "day": 0, "mapping": true, "format": "kitti", "path": "seq/00",
//                    "poses": "poses/00.tum", "odometry": "odo/00.tum"}, ...]}
// name (string, unique, one path component: it names output files and job ids; safe_name_component,
// formats/util/output_guard.h), day (integer, days since the first traversal's day) and mapping (true: maps
// are built from it; false: it is localised) are required; the rest is optional:
//   format    robotcar | kitti | pcd; default: detected from the folder (detect_source_format)
//   path      the traversal's folder, relative to the data set folder; default: name
//   poses     kitti, pcd: the sensor poses (TUM, the source's z-up frames; `--poses`), relative to
//             the data set folder; default: the source's own (poses.txt + calib.txt, VIEWPOINT)
//   odometry  kitti, pcd: the localisation's odometry (TUM, the project's z-down frames;
//             `localize --odometry`); default: derived from the poses with the run's seed
// Other keys (those `simulate` writes: index_in_day, scans, start_us) are read over. One world frame
// per data set: RobotCar traversals take it from the first one's INS (eq. 3), KITTI and PCD
// traversals from their poses, which must therefore share one frame; the two do not mix.
#include <string>
#include <vector>

namespace steadymap {

struct TraversalEntry {
  std::string name;      ///< e.g. 2019-01-10-11-46-21-radar-oxford-10k
  std::string path;      ///< Folder of the traversal, or an MCAP bag (data set folder / path, or / name).
  int day = 0;           ///< Days since the first traversal's day.
  bool mapping = false;  ///< Maps are built from it; else it is localised.
  /// "robotcar", "kitti", "pcd" or "mcap": as given, else detected from the folder (or bag).
  std::string format = "robotcar";
  bool format_given = false;  ///< The index names the format (the jobs then pass --format).
  std::string poses;     ///< TUM file of the sensor poses (kitti, pcd), or "".
  std::string odometry;  ///< TUM file of the odometry (kitti, pcd), or "".
  /// mcap (path a bag): the topics of the scans, the poses and the odometry (--topic, --poses-topic,
  /// --odometry-topic), or "" (the bag's only one, CONVENTIONS §2.4).
  std::string cloud_topic, poses_topic, odometry_topic;
  /// The simulator's truth of a RobotCar-layout traversal: truth/poses_velodyne.tum (score jobs and
  /// ate_truth need it), or "" when there is none.
  std::string truth;
};

/// <data_dir>/preset.json, checked whole (no key given twice in one object: the key's path and both
/// lines named) and entry by entry: the keys' types, the name, the format, that the folder and the
/// poses and odometry files exist, and that RobotCar and KITTI/PCD traversals do not mix.
/// InputError naming the file, the entry (traversals[i]) and the reason otherwise. (Names given
/// twice, no mapping or no localisation traversal: refuse_degenerate_plan, plan_checks.h.)
std::vector<TraversalEntry> read_dataset_index(const std::string& data_dir);

}  // namespace steadymap
