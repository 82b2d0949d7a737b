#pragma once
// One RobotCar traversal folder (CONVENTIONS §1.1):
//   velodyne_left.timestamps, velodyne_left/<stamp>.bin|.png, velodyne_left_labels/<stamp>.label,
//   gps/ins.csv, gps/gps.csv, gt/radar_odometry.csv, vo/vo.csv, optional extrinsics/.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/converters/gps.h"
#include "steadymap/converters/ins.h"
#include "steadymap/converters/radar_odometry.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

class Traversal {
 public:
  /// Opens `dir`. Throws InputError when it is not a folder. If velodyne_left.timestamps exists it
  /// is read, and every stamp it lists must have a .bin or a .png: a missing one is an error that
  /// names the stamp, the line and the files looked for.
  explicit Traversal(const std::string& dir);

  const std::string& dir() const { return dir_; }
  /// The folder's base name, e.g. "2019-01-10-14-36-48-radar-oxford-10k".
  std::string name() const;

  bool has_velodyne() const { return has_velodyne_; }
  /// Scan stamps in file order. Throws InputError when the traversal has no velodyne_left.timestamps.
  const std::vector<Timestamp>& velodyne_stamps() const;
  /// The stamps within [from_us, to_us] (inclusive).
  std::vector<Timestamp> velodyne_stamps_between(Timestamp from_us, Timestamp to_us) const;
  std::string velodyne_timestamps_path() const;
  std::string scan_path_bin(Timestamp stamp) const;
  std::string scan_path_png(Timestamp stamp) const;
  /// <dir>/velodyne_left_labels/<stamp>.label
  std::string labels_path(Timestamp stamp) const;
  bool has_labels(Timestamp stamp) const;
  /// The scan at `stamp`: the .bin if it exists, else the .png; stamp_us = stamp.
  VelodyneScan read_scan(Timestamp stamp) const;
  /// The labels of the scan at `stamp` (count must equal point_count).
  std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t point_count) const;

  std::string ins_path() const;             ///< <dir>/gps/ins.csv
  std::string gps_path() const;             ///< <dir>/gps/gps.csv
  std::string radar_odometry_path() const;  ///< <dir>/gt/radar_odometry.csv
  std::string vo_path() const;              ///< <dir>/vo/vo.csv
  std::string extrinsics_dir() const;       ///< <dir>/extrinsics
  bool has_ins() const;
  bool has_gps() const;
  bool has_radar_odometry() const;
  bool has_vo() const;
  InsLog read_ins() const;
  std::vector<GpsRecord> read_gps() const;
  std::vector<RadarOdometryRecord> read_radar_odometry() const;

 private:
  std::string dir_;
  bool has_velodyne_ = false;
  std::vector<Timestamp> velodyne_stamps_;
};

}  // namespace steadymap
