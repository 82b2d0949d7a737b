#include "steadymap/converters/traversal.h"

#include <algorithm>
#include <filesystem>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/timestamps.h"
#include "steadymap/formats/core/error.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

std::string join(const std::string& dir, const std::string& relative) { return (fs::path(dir) / relative).string(); }
bool is_file(const std::string& path) { return fs::is_regular_file(path); }

}  // namespace

Traversal::Traversal(const std::string& dir) : dir_(dir) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  if (!fs::is_directory(dir_)) throw InputError(located(dir, "", "expected a traversal folder, found none"));
  const std::string listing = velodyne_timestamps_path();
  has_velodyne_ = is_file(listing);
  if (!has_velodyne_) return;
  const std::vector<FrameStamp> frames = read_timestamps(listing);
  velodyne_stamps_.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Timestamp t = frames[i].stamp_us;
    if (!is_file(scan_path_bin(t)) && !is_file(scan_path_png(t))) {
      throw InputError(located(listing, "line " + std::to_string(i + 1),
                               "lists scan " + std::to_string(t) + " but neither " + scan_path_bin(t) + " nor " +
                                   scan_path_png(t) + " exists"));
    }
    velodyne_stamps_.push_back(t);
  }
}

std::string Traversal::name() const { return fs::path(dir_).filename().string(); }

const std::vector<Timestamp>& Traversal::velodyne_stamps() const {
  if (!has_velodyne_)
    throw InputError(located(velodyne_timestamps_path(), "", "expected the Velodyne scan list, found no such file"));
  return velodyne_stamps_;
}

std::vector<Timestamp> Traversal::velodyne_stamps_between(Timestamp from_us, Timestamp to_us) const {
  const std::vector<Timestamp>& all = velodyne_stamps();
  return std::vector<Timestamp>(std::lower_bound(all.begin(), all.end(), from_us),
                                std::upper_bound(all.begin(), all.end(), to_us));
}

std::string Traversal::velodyne_timestamps_path() const { return join(dir_, "velodyne_left.timestamps"); }
std::string Traversal::scan_path_bin(Timestamp stamp) const {
  return join(dir_, "velodyne_left/" + std::to_string(stamp) + ".bin");
}
std::string Traversal::scan_path_png(Timestamp stamp) const {
  return join(dir_, "velodyne_left/" + std::to_string(stamp) + ".png");
}
std::string Traversal::labels_path(Timestamp stamp) const {
  return join(dir_, "velodyne_left_labels/" + std::to_string(stamp) + ".label");
}
bool Traversal::has_labels(Timestamp stamp) const { return is_file(labels_path(stamp)); }

VelodyneScan Traversal::read_scan(Timestamp stamp) const {
  const std::string bin = scan_path_bin(stamp);
  VelodyneScan scan = is_file(bin) ? read_velodyne_bin(bin) : read_velodyne_png(scan_path_png(stamp));
  scan.stamp_us = stamp;
  return scan;
}

std::vector<std::uint32_t> Traversal::read_scan_labels(Timestamp stamp, std::size_t point_count) const {
  return read_labels(labels_path(stamp), point_count);
}

std::string Traversal::ins_path() const { return join(dir_, "gps/ins.csv"); }
std::string Traversal::gps_path() const { return join(dir_, "gps/gps.csv"); }
std::string Traversal::radar_odometry_path() const { return join(dir_, "gt/radar_odometry.csv"); }
std::string Traversal::vo_path() const { return join(dir_, "vo/vo.csv"); }
std::string Traversal::extrinsics_dir() const { return join(dir_, "extrinsics"); }
bool Traversal::has_ins() const { return is_file(ins_path()); }
bool Traversal::has_gps() const { return is_file(gps_path()); }
bool Traversal::has_radar_odometry() const { return is_file(radar_odometry_path()); }
bool Traversal::has_vo() const { return is_file(vo_path()); }
InsLog Traversal::read_ins() const { return read_ins_csv(ins_path()); }
std::vector<GpsRecord> Traversal::read_gps() const { return read_gps_csv(gps_path()); }
std::vector<RadarOdometryRecord> Traversal::read_radar_odometry() const {
  return read_radar_odometry_csv(radar_odometry_path());
}

}  // namespace steadymap
