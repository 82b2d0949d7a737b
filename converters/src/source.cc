// The three sequence readers behind Source (source.h); PCL's part of the pcd reader is in pcd_io.cc.
#include "steadymap/converters/source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "text_reader.h"

namespace fs = std::filesystem;

namespace steadymap {

const char* to_string(SourceFormat format) {
  switch (format) {
    case SourceFormat::kRobotCar: return "robotcar";
    case SourceFormat::kKitti: return "kitti";
    case SourceFormat::kPcd: return "pcd";
  }
  return "?";
}

SourceFormat parse_source_format(const std::string& name) {
  if (name == "robotcar") return SourceFormat::kRobotCar;
  if (name == "kitti") return SourceFormat::kKitti;
  if (name == "pcd") return SourceFormat::kPcd;
  throw InputError("--format: expected robotcar, kitti or pcd, found " + quote_input(name));
}

Eigen::Isometry3d z_up_to_z_down() {
  Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
  F.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return F;
}

Source::Source(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
}

std::string Source::name() const { return fs::path(dir_).filename().string(); }

SensorTrajectory Source::poses() const {
  throw InputError(located(dir_, "", std::string("a ") + to_string(format()) + " source holds no sensor poses"));
}

std::size_t Source::index_of(Timestamp stamp) const {
  const std::vector<Timestamp>& s = stamps();
  const auto it = std::lower_bound(s.begin(), s.end(), stamp);
  if (it == s.end() || *it != stamp) throw InputError(located(dir_, "", "no scan has the stamp " + std::to_string(stamp)));
  return static_cast<std::size_t>(it - s.begin());
}

namespace {

bool is_file(const fs::path& p) { return fs::is_regular_file(p); }

/// The files of `dir` ending in `ext`, sorted by (length, name) so that unpadded numbers sort too.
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

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

/// A trajectory in the project's frames from z-up T_world_lidar poses.
Trajectory to_z_down(const std::vector<Timestamp>& stamps, const std::vector<Eigen::Isometry3d>& T_z_up, const std::string& source) {
  const Eigen::Isometry3d F = z_up_to_z_down();
  std::vector<StampedPose> poses(stamps.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) poses[i] = {stamps[i], F * T_z_up[i] * F};
  return Trajectory(std::move(poses), source);
}

/// A z-up scan (x forward, y left, z up) as a scan in the project's sensor frame: (x, −y, −z).
VelodyneScan z_up_scan(Timestamp stamp, std::vector<Eigen::Vector3f> points, std::vector<float> intensity) {
  VelodyneScan scan;
  scan.stamp_us = stamp;
  scan.points_sensor = std::move(points);
  for (Eigen::Vector3f& p : scan.points_sensor) p = Eigen::Vector3f(p.x(), -p.y(), -p.z());
  scan.intensity = intensity.empty() ? std::vector<float>(scan.points_sensor.size(), 0.0f) : std::move(intensity);
  return scan;
}

// ---------------------------------------------------------------------------------------------
class RobotCarSource final : public Source {
 public:
  explicit RobotCarSource(const std::string& dir) : Source(dir), t_(dir) {}
  SourceFormat format() const override { return SourceFormat::kRobotCar; }
  const std::vector<Timestamp>& stamps() const override { return t_.velodyne_stamps(); }
  VelodyneScan read_scan(Timestamp stamp) const override { return t_.read_scan(stamp); }
  std::string scan_path(Timestamp stamp) const override {
    return is_file(t_.scan_path_bin(stamp)) ? t_.scan_path_bin(stamp) : t_.scan_path_png(stamp);
  }
  std::string labels_path(Timestamp stamp) const override { return t_.labels_path(stamp); }
  bool has_labels(Timestamp stamp) const override { return t_.has_labels(stamp); }
  std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t n) const override { return t_.read_scan_labels(stamp, n); }
  std::string label_file_name(Timestamp stamp) const override { return std::to_string(stamp) + ".label"; }
  const Traversal* robotcar() const override { return &t_; }

 private:
  Traversal t_;
};

// ---------------------------------------------------------------------------------------------
/// A folder of scan files (kitti, pcd): stamps, files and z-up poses converted to z down.
class ScanFileSource : public Source {
 public:
  using Source::Source;
  const std::vector<Timestamp>& stamps() const override { return stamps_; }
  std::string scan_path(Timestamp stamp) const override { return scans_[index_of(stamp)]; }
  std::string label_file_name(Timestamp stamp) const override { return stem(scan_path(stamp)) + ".label"; }
  bool has_poses() const override { return has_poses_; }
  SensorTrajectory poses() const override { return has_poses_ ? poses_ : Source::poses(); }
  std::string poses_description() const override { return poses_used_; }
  bool motion_compensated() const override { return true; }

 protected:
  std::vector<std::string> scans_;
  std::vector<Timestamp> stamps_;
  SensorTrajectory poses_;
  bool has_poses_ = false;
  std::string poses_used_;
};

// ---------------------------------------------------------------------------------------------
/// Scan i stamped i · period [s] (a folder without times.txt).
std::vector<Timestamp> evenly_spaced(std::size_t count, double period_s) {
  std::vector<Timestamp> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(std::llround(static_cast<double>(i) * period_s * 1e6));
  return out;
}

/// The number a KITTI scan file is named by ("000123.bin" → 123), or -1 when its stem is not a
/// whole number of at most 9 digits.
std::int64_t scan_number(const std::string& path) {
  const std::string s = stem(path);
  std::int64_t n = -1;
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
  return detail::parse_int64(s, &n) ? n : -1;
}

/// Scan n pairs with line n + 1 of times.txt and poses.txt, so the scans (in order) must be
/// numbered 0, 1, …, N − 1: a gap or a scan not named by its number is refused, naming the scan.
void check_scan_numbers(const std::vector<std::string>& scans, const std::string& paired_with) {
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const std::int64_t n = scan_number(scans[i]);
    if (n < 0) {
      throw InputError(located(scans[i], "scan number", "expected a scan named by its number (NNNNNN.bin, paired with that line of " +
                                                            paired_with + "), found " + quote_input(fs::path(scans[i]).filename().string())));
    }
    if (n != static_cast<std::int64_t>(i)) {
      char want[24];
      std::snprintf(want, sizeof want, "%06zu", i);
      throw InputError(located(scans[i], "scan number", std::string("expected scan ") + want + " next (scans numbered 0, 1, 2, … without gaps: scan n " +
                                                            "pairs with line n + 1 of " + paired_with + "), found scan " + std::to_string(n) +
                                                            (n > static_cast<std::int64_t>(i) ? " (a gap: " + std::string(want) + ".bin is missing)" : " again")));
    }
  }
}

/// poses.txt of the sequence, or the odometry kit's <root>/poses/NN.txt beside sequences/; "" if neither exists.
std::string kitti_poses_file(const fs::path& root, const std::string& name) {
  const fs::path beside = root / "poses.txt";
  if (is_file(beside)) return beside.string();
  const fs::path odometry = root.parent_path().parent_path() / "poses" / (name + ".txt");
  return is_file(odometry) ? odometry.string() : "";
}

class KittiSource final : public ScanFileSource {
 public:
  KittiSource(const std::string& dir, const SourceOptions& o) : ScanFileSource(dir) {
    const fs::path root(this->dir());
    scans_ = files_with_extension(root / "velodyne", ".bin");
    if (scans_.empty()) {
      throw InputError(located((root / "velodyne").string(), "", "expected KITTI scans velodyne/NNNNNN.bin, found none"));
    }
    const std::string times = (root / "times.txt").string();
    const std::string poses = o.poses_tum.empty() ? kitti_poses_file(root, name()) : "";
    if (is_file(times) || !poses.empty()) {  // files whose lines pair with the scans by number
      check_scan_numbers(scans_, is_file(times) && !poses.empty() ? "times.txt and " + poses : is_file(times) ? "times.txt" : poses);
    }
    stamps_ = is_file(times) ? read_times(times) : evenly_spaced(scans_.size(), o.scan_period_s);
    if (!o.poses_tum.empty()) {
      read_tum_poses(o.poses_tum);
    } else if (!poses.empty()) {
      read_poses_txt(poses, (root / "calib.txt").string());
    }  // else no poses: scans only (localize with --odometry, no build)
  }
  SourceFormat format() const override { return SourceFormat::kKitti; }
  VelodyneScan read_scan(Timestamp stamp) const override {
    SemanticKittiScan k = read_semantickitti_bin(scan_path(stamp));
    return z_up_scan(stamp, std::move(k.points_sensor), std::move(k.remission));
  }
  std::string labels_path(Timestamp stamp) const override { return (fs::path(dir()) / "labels" / label_file_name(stamp)).string(); }
  bool has_labels(Timestamp stamp) const override { return is_file(labels_path(stamp)); }
  std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t n) const override { return read_labels(labels_path(stamp), n); }

 private:
  std::vector<Timestamp> read_times(const std::string& times) const {
    std::vector<Timestamp> t = read_kitti_times(times);
    if (t.size() != scans_.size()) {
      throw InputError(located(times, "line count", "expected " + std::to_string(scans_.size()) + " times (one per scan in velodyne/), found " +
                                                        std::to_string(t.size())));
    }
    return t;
  }

  void read_tum_poses(const std::string& tum_path) {
    const Trajectory tum = read_tum(tum_path);
    std::vector<Timestamp> s;
    std::vector<Eigen::Isometry3d> T;
    for (const StampedPose& p : tum.poses()) s.push_back(p.stamp_us), T.push_back(p.T_world_body);
    poses_ = SensorTrajectory(to_z_down(s, T, tum_path), Eigen::Isometry3d::Identity());
    has_poses_ = true;
    poses_used_ = "TUM " + tum_path + " (z up, converted to z down)";
  }

  void read_poses_txt(const std::string& poses, const std::string& calib) {
    if (!is_file(calib)) {
      throw InputError(located(calib, "", "expected the KITTI calibration with Tr (lidar → camera 0) to read " + poses + ", found no such file"));
    }
    const std::vector<Eigen::Isometry3d> P = read_kitti_poses(poses);
    if (P.size() != scans_.size()) {
      throw InputError(located(poses, "line count", "expected " + std::to_string(scans_.size()) + " poses (one per scan in velodyne/), found " +
                                                        std::to_string(P.size())));
    }
    const std::vector<Eigen::Isometry3d> T = kitti_lidar_poses(P, read_kitti_calib_tr(calib));
    std::vector<StampedPose> sp(T.size());
    for (std::size_t i = 0; i < T.size(); ++i) sp[i] = {stamps_[i], T[i]};
    poses_ = SensorTrajectory(Trajectory(std::move(sp), poses), Eigen::Isometry3d::Identity());
    has_poses_ = true;
    poses_used_ = "KITTI " + poses + " with Tr of " + calib + " (T_world_lidar = inv(Tr)·P·Tr, converted to z down)";
  }
};

// ---------------------------------------------------------------------------------------------
fs::path pcd_folder(const fs::path& dir) {
  return files_with_extension(dir, ".pcd").empty() && !files_with_extension(dir / "pcd", ".pcd").empty() ? dir / "pcd" : dir;
}

class PcdSource final : public ScanFileSource {
 public:
  PcdSource(const std::string& dir, const SourceOptions& o) : ScanFileSource(dir) {
    const fs::path folder = pcd_folder(this->dir());
    scans_ = files_with_extension(folder, ".pcd");
    if (scans_.empty()) throw InputError(located(this->dir(), "", "expected PCD scans (*.pcd here or in pcd/), found none"));
    std::vector<Eigen::Isometry3d> T;
    if (!o.poses_tum.empty()) {
      const Trajectory tum = read_tum(o.poses_tum);
      if (tum.size() != scans_.size()) {
        throw InputError(located(o.poses_tum, "line count", "expected " + std::to_string(scans_.size()) + " poses (one per PCD scan in " +
                                                                folder.string() + "), found " + std::to_string(tum.size())));
      }
      for (const StampedPose& p : tum.poses()) stamps_.push_back(p.stamp_us), T.push_back(p.T_world_body);
      poses_used_ = "TUM " + o.poses_tum + " (z up, converted to z down)";
    } else {
      for (const std::string& s : scans_) T.push_back(read_pcd_viewpoint(s));
      const std::string times = (folder / "times.txt").string();
      if (is_file(times)) {
        stamps_ = read_kitti_times(times);
        if (stamps_.size() != scans_.size()) {
          throw InputError(located(times, "line count", "expected " + std::to_string(scans_.size()) + " times (one per PCD scan), found " +
                                                            std::to_string(stamps_.size())));
        }
      } else {
        stamps_ = evenly_spaced(scans_.size(), o.scan_period_s);
      }
      poses_used_ = "VIEWPOINT of each PCD in " + folder.string() + " (z up, converted to z down)" +
                    (is_file(times) ? ", stamps from " + times : ", no times.txt: scan i at i·" + std::to_string(o.scan_period_s) + " s");
    }
    poses_ = SensorTrajectory(to_z_down(stamps_, T, folder.string()), Eigen::Isometry3d::Identity());
    has_poses_ = true;
  }
  SourceFormat format() const override { return SourceFormat::kPcd; }
  VelodyneScan read_scan(Timestamp stamp) const override {
    PcdScan p = read_pcd_scan(scan_path(stamp));
    return z_up_scan(stamp, std::move(p.points), std::move(p.intensity));
  }
  std::string labels_path(Timestamp stamp) const override { return scan_path(stamp); }
  bool has_labels(Timestamp stamp) const override { return pcd_has_label_field(scan_path(stamp)); }
  std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t n) const override {
    const std::string path = scan_path(stamp);
    PcdScan p = read_pcd_scan(path);
    if (p.labels.empty()) throw InputError(located(path, "label", "expected a label field (one uint32 per point), found none"));
    if (p.labels.size() != n) {
      throw InputError(located(path, "label count", "expected " + std::to_string(n) + " labels (one per scan point), found " + std::to_string(p.labels.size())));
    }
    return std::move(p.labels);
  }
};

}  // namespace

SourceFormat detect_source_format(const std::string& dir) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw InputError(located(dir, "", "expected a traversal folder, found none"));
  if (is_file(root / "velodyne_left.timestamps") || fs::is_directory(root / "velodyne_left")) return SourceFormat::kRobotCar;
  // RobotCar logs without scans (ground truth or GPS only): the RobotCar reader names what is missing
  if (fs::is_directory(root / "gt") || fs::is_directory(root / "gps")) return SourceFormat::kRobotCar;
  if (!files_with_extension(root / "velodyne", ".bin").empty()) return SourceFormat::kKitti;
  if (!files_with_extension(pcd_folder(root), ".pcd").empty()) return SourceFormat::kPcd;
  throw InputError(located(dir, "", "expected a RobotCar traversal (velodyne_left.timestamps or velodyne_left/), a KITTI sequence "
                                    "(velodyne/*.bin) or a PCD folder (*.pcd here or in pcd/), found none of them (use --format to say which)"));
}

std::unique_ptr<Source> open_robotcar_source(const std::string& dir) { return std::make_unique<RobotCarSource>(dir); }

std::unique_ptr<Source> open_source(const std::string& dir, const SourceOptions& options) {
  const SourceFormat f = options.format.empty() || options.format == "auto" ? detect_source_format(dir) : parse_source_format(options.format);
  if (!fs::is_directory(dir)) throw InputError(located(dir, "", "expected a traversal folder, found none"));
  switch (f) {
    case SourceFormat::kRobotCar:
      if (!options.poses_tum.empty()) throw InputError(located(options.poses_tum, "", "a TUM pose file is for kitti and pcd sources; " + dir + " is a RobotCar traversal"));
      return open_robotcar_source(dir);
    case SourceFormat::kKitti: return std::make_unique<KittiSource>(dir, options);
    case SourceFormat::kPcd: return std::make_unique<PcdSource>(dir, options);
  }
  return nullptr;
}

// ---- KITTI text files ----

namespace {

/// `count` finite numbers separated by spaces from `text`; InputError at (path, line) otherwise.
std::vector<double> numbers(const std::string& text, std::size_t count, const detail::LineReader& r, const std::string& what) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string token;
  while (in >> token) {
    double x = 0.0;
    if (!detail::parse_finite(token, &x)) throw InputError(located(r.path(), r.where(), "expected a finite number in " + what + ", found " + quote_input(token)));
    v.push_back(x);
  }
  if (v.size() != count) {
    throw InputError(located(r.path(), r.where(), "expected " + std::to_string(count) + " numbers (" + what + "), found " + std::to_string(v.size())));
  }
  return v;
}

Eigen::Isometry3d matrix_3x4(const std::vector<double>& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  return T;
}

/// How far a matrix printed to 6 significant digits may be from a rotation (RᵀR − I, det − 1);
/// KITTI's own poses and Tr are within 3e-7. A larger error is not a rotation (a scale, a shear,
/// a singular or a mirrored block).
constexpr double kRotationTolerance = 1e-4;

/// A 3×4 matrix [R | t] (poses.txt, calib.txt's Tr) must be a rigid transform: R a rotation
/// (RᵀR = I and det R = +1 within kRotationTolerance) and t within kMaxCoordinate_m.
void check_rigid(const Eigen::Isometry3d& T, const detail::LineReader& r, const std::string& where, const std::string& what) {
  const Eigen::Matrix3d R = T.matrix().topLeftCorner<3, 3>();
  const double orthonormal = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), det = R.determinant();
  if (!(orthonormal <= kRotationTolerance) || !(std::abs(det - 1.0) <= kRotationTolerance)) {
    throw InputError(located(r.path(), where, "expected " + what + " with a rotation block (RᵀR = I and det R = +1 within " +
                                                  detail::number_text(kRotationTolerance) + "), found max |RᵀR − I| = " + detail::number_text(orthonormal) +
                                                  ", det R = " + detail::number_text(det)));
  }
  const double far = T.translation().cwiseAbs().maxCoeff();
  if (!(far <= detail::kMaxCoordinate_m)) {
    throw InputError(located(r.path(), where, "expected " + what + " with a translation within " + detail::number_text(detail::kMaxCoordinate_m) +
                                                  " m, found " + detail::number_text(far) + " m"));
  }
}

/// No scan time lies farther than this from its sequence's clock origin [s] (3000 years): a
/// larger one is a corrupt record, and would overflow the µs stamps.
constexpr double kMaxTime_s = 1e11;

}  // namespace

Eigen::Isometry3d read_kitti_calib_tr(const std::string& path) {
  detail::LineReader r(path, "KITTI calib.txt");
  std::map<std::string, int> key_line;  // each key at most once
  std::string line;
  Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();
  while (r.next(&line)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon);
    if (const auto [it, first] = key_line.emplace(key, r.line_number()); !first) {
      throw InputError(located(path, r.where() + ", key " + quote_input(key), "expected each key once, found it again (first on line " +
                                                                                  std::to_string(it->second) + ")"));
    }
    if (key != "Tr") continue;
    Tr = matrix_3x4(numbers(line.substr(colon + 1), 12, r, "the 3×4 matrix Tr, row-major"));
    check_rigid(Tr, r, r.where() + ", key 'Tr'", "the lidar → camera 0 transform Tr");
  }
  if (!key_line.count("Tr")) throw InputError(located(path, "", "expected a line \"Tr: <12 numbers>\" (lidar → camera 0), found none"));
  return Tr;
}

std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path) {
  detail::LineReader r(path, "KITTI poses.txt");
  std::vector<Eigen::Isometry3d> out;
  std::string line;
  while (r.next(&line)) {
    out.push_back(matrix_3x4(numbers(line, 12, r, "a 3×4 pose matrix, row-major")));
    check_rigid(out.back(), r, r.where(), "a pose");
  }
  if (out.empty()) throw InputError(located(path, "", "expected one 3×4 pose per line, found an empty file"));
  return out;
}

std::vector<Timestamp> read_kitti_times(const std::string& path) {
  detail::LineReader r(path, "times.txt");
  std::vector<Timestamp> out;
  std::string line;
  while (r.next(&line)) {
    const double s = numbers(line, 1, r, "the scan time in seconds")[0];
    if (std::abs(s) > kMaxTime_s) {
      throw InputError(located(path, r.where(), "expected a scan time in seconds, |value| ≤ " + detail::number_text(kMaxTime_s) + ", found " + detail::number_text(s)));
    }
    const Timestamp t = std::llround(s * 1e6);
    detail::check_increasing(path, r.where(), out.empty() ? 0 : out.back(), t, !out.empty());
    out.push_back(t);
  }
  if (out.empty()) throw InputError(located(path, "", "expected one time (s) per line, found an empty file"));
  return out;
}

std::vector<Eigen::Isometry3d> kitti_lidar_poses(const std::vector<Eigen::Isometry3d>& P, const Eigen::Isometry3d& Tr) {
  // The full inverse: calib.txt's Tr is orthonormal to its 10 printed digits only, and P_0 = I
  // must give the identity.
  const Eigen::Isometry3d F = z_up_to_z_down(), Tr_inv(Tr.matrix().inverse());
  std::vector<Eigen::Isometry3d> out;
  out.reserve(P.size());
  for (const Eigen::Isometry3d& p : P) out.push_back(F * Tr_inv * p * Tr * F);
  return out;
}

std::string kitti_matrix_line(const Eigen::Isometry3d& T) {
  std::string line;
  char buf[40];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", T.matrix()(r, c));
      line += (line.empty() ? "" : " ") + std::string(buf);
    }
  }
  return line;
}

}  // namespace steadymap
