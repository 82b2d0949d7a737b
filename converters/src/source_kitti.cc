// The kitti reader behind Source (source.h, CONVENTIONS §2.2): a (Semantic)KITTI sequence,
// velodyne/NNNNNN.bin (float32 x y z intensity, interleaved, z up), optional labels/NNNNNN.label,
// times.txt (s; without it 0.1 s apart), poses.txt (camera 0 frame, 12 numbers a line) with
// calib.txt (Tr), T_world_lidar = inv(Tr)·P·Tr, or a TUM file of the lidar's poses.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "source_scan_files.h"
#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "text_reader.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

using detail::evenly_spaced;
using detail::files_with_extension;
using detail::to_z_down;
using detail::z_up_scan;

bool is_file(const fs::path& p) { return fs::is_regular_file(p); }
std::string stem(const std::string& path) { return fs::path(path).stem().string(); }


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

class KittiSource final : public detail::ScanFileSource {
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
  std::string format() const override { return "kitti"; }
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
    poses_name_ = "TUM " + tum_path;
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
    poses_name_ = "KITTI " + poses;
    poses_used_ = "KITTI " + poses + " with Tr of " + calib + " (T_world_lidar = inv(Tr)·P·Tr, converted to z down)";
  }
};

bool is_kitti(const std::string& path) { return !files_with_extension(fs::path(path) / "velodyne", ".bin").empty(); }

std::unique_ptr<Source> open_kitti(const std::string& path, const SourceOptions& options) {
  if (!fs::is_directory(path)) throw InputError(located(path, "", "expected a traversal folder, found none"));
  return std::make_unique<KittiSource>(path, options);
}

}  // namespace

SourceFormat kitti_source_format() {
  return {"kitti", "kitti (velodyne/*.bin, times.txt, poses.txt + calib.txt)", "a KITTI sequence (velodyne/*.bin)", is_kitti, open_kitti};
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
