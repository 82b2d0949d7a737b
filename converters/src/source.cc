// The interface every sequence reader sits behind (source.h): the registry's look-ups, detection,
// the --format help, and what the scan-file readers (kitti, pcd) share.
#include "steadymap/converters/source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "source_scan_files.h"
#include "steadymap/converters/ground_truth.h"
#include "steadymap/formats/core/error.h"

namespace fs = std::filesystem;

namespace steadymap {

Eigen::Isometry3d z_up_to_z_down() {
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  F.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return F;
}

Trajectory SourcePoses::at(const std::vector<Timestamp>& stamps, std::size_t* outside) const {
  if (max_gap_us > 0) return ins_velodyne_trajectory(trajectory.T_world_body(), trajectory.T_body_sensor(), stamps, max_gap_us);
  return velodyne_trajectory(trajectory.T_world_body(), trajectory.T_body_sensor(), stamps, outside);
}

Source::Source(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
}

std::string Source::name() const { return fs::path(dir_).filename().string(); }

WorldFrame Source::world_frame() const {
  WorldFrame w;
  w.source = "the sensor poses' own frame of " + dir_ + " (not georeferenced)";
  return w;
}

SourcePoses Source::odometry(const PoseOptions&) const {
  throw InputError(located(dir_, "", "a " + format() + " source records no odometry"));
}

std::size_t Source::index_of(Timestamp stamp) const {
  const std::vector<Timestamp>& s = stamps();
  const auto it = std::lower_bound(s.begin(), s.end(), stamp);
  if (it == s.end() || *it != stamp) throw InputError(located(dir_, "", "no scan has the stamp " + std::to_string(stamp)));
  return static_cast<std::size_t>(it - s.begin());
}

// ---- The registry ----

namespace {

/// "a", "a or b", "a, b or c".
std::string join_or(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
  return out;
}

std::vector<std::string> field(std::string SourceFormat::*member) {
  std::vector<std::string> out;
  for (const SourceFormat& f : source_formats()) out.push_back(f.*member);
  return out;
}

}  // namespace

std::string source_format_names() { return join_or(field(&SourceFormat::name)); }

std::string source_format_help() {
  return "Sequence layout: " + join_or(field(&SourceFormat::help)) + "; default: detected from the folder";
}

const SourceFormat* find_source_format(const std::string& name) {
  for (const SourceFormat& f : source_formats()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

const SourceFormat& parse_source_format(const std::string& name) {
  if (const SourceFormat* f = find_source_format(name)) return *f;
  throw InputError("--format: expected " + source_format_names() + ", found " + quote_input(name));
}

std::string detect_source_format(const std::string& path) {
  if (!fs::exists(path)) throw InputError(located(path, "", "expected a traversal folder, found none"));
  for (const SourceFormat& f : source_formats()) {
    if (f.detect(path)) return f.name;
  }
  throw InputError(located(path, "", "expected " + join_or(field(&SourceFormat::looked_for)) + ", found none of them (use --format to say which)"));
}

std::unique_ptr<Source> open_source(const std::string& path, const SourceOptions& options) {
  const std::string name = options.format.empty() || options.format == "auto" ? detect_source_format(path) : options.format;
  return parse_source_format(name).open(path, options);
}

// ---- What the scan-file readers share ----

namespace detail {

std::vector<std::string> files_with_extension(const fs::path& dir, const std::string& ext) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    const std::string sa = fs::path(a).filename().string(), sb = fs::path(b).filename().string();
    return sa.size() != sb.size() ? sa.size() < sb.size() : sa < sb;
  });
  return out;
}

Trajectory to_z_down(const std::vector<Timestamp>& stamps, const std::vector<Eigen::Isometry3d>& T_z_up, const std::string& source) {
  const Eigen::Isometry3d F = z_up_to_z_down();
  std::vector<StampedPose> poses(stamps.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) poses[i] = {stamps[i], F * T_z_up[i] * F};
  return Trajectory(std::move(poses), source);
}

VelodyneScan z_up_scan(Timestamp stamp, std::vector<Eigen::Vector3f> points, std::vector<float> intensity) {
  VelodyneScan scan;
  scan.stamp_us = stamp;
  scan.points_sensor = std::move(points);
  for (Eigen::Vector3f& p : scan.points_sensor) p = Eigen::Vector3f(p.x(), -p.y(), -p.z());
  scan.intensity = intensity.empty() ? std::vector<float>(scan.points_sensor.size(), 0.0f) : std::move(intensity);
  return scan;
}

std::vector<Timestamp> evenly_spaced(std::size_t count, double period_s) {
  std::vector<Timestamp> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(std::llround(static_cast<double>(i) * period_s * 1e6));
  return out;
}

void refuse_other_poses(const Source& source, const PoseOptions& options) {
  if (options.poses == PoseSource::kGroundTruth) return;
  throw InputError(located(source.dir(), "", std::string("--poses ") + to_string(options.poses) +
                                                 " is for RobotCar-layout traversals (truth: the simulator's truth, ins: gps/ins.csv); this is a " +
                                                 source.format() + " sequence (its own poses are the default)"));
}

SourcePoses ScanFileSource::ground_truth(const PoseOptions& options) const {
  refuse_other_poses(*this, options);
  if (!has_poses_) {
    throw InputError(located(dir(), "", "expected sensor poses (KITTI poses.txt with calib.txt, or --poses FILE.tum), found none"));
  }
  SourcePoses p;
  p.trajectory = poses_;
  p.name = poses_name_;
  p.description = poses_used_;
  p.report = "poses           " + poses_used_ + "\n";
  return p;
}

}  // namespace detail
}  // namespace steadymap
