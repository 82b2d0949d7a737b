// The data sets of the realism report: which layout a folder has, its scans in order, and where
// each scan's classes come from.
#include <algorithm>
#include <filesystem>
#include <utility>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/converters/truth.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/realism_report.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

/// The regular files in `dir` ending in `ext`, sorted by name.
std::vector<fs::path> files_with(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string no_scans(const fs::path& where, const std::string& expected) {
  return located(where.string(), "", "expected " + expected + ", found none");
}

/// The scans of velodyne_left/: listed by velodyne_left.timestamps if present (Traversal checks
/// each), else the <stamp>.bin / .png files in stamp order (.bin preferred).
std::vector<Timestamp> robotcar_stamps(const Traversal& t) {
  if (t.has_velodyne()) return t.velodyne_stamps();
  std::vector<Timestamp> stamps;
  for (const char* ext : {".bin", ".png"}) {
    for (const fs::path& p : files_with(fs::path(t.dir()) / "velodyne_left", ext)) {
      if (const Timestamp s = stamp_from_filename(p.string()); s != 0) stamps.push_back(s);
    }
  }
  std::sort(stamps.begin(), stamps.end());
  stamps.erase(std::unique(stamps.begin(), stamps.end()), stamps.end());
  return stamps;
}

RealismDataSet open_robotcar(const fs::path& dir) {
  const Traversal t(dir.string());
  RealismDataSet set;
  set.layout = "robotcar";
  const std::vector<Timestamp> stamps = robotcar_stamps(t);
  if (stamps.empty()) throw InputError(no_scans(dir / "velodyne_left", "scans <stamp>.bin or <stamp>.png"));
  const bool truth = fs::is_directory(dir / "truth");
  const bool labels = !truth && fs::is_directory(dir / "velodyne_left_labels");
  set.class_source = truth ? "truth" : labels ? "labels" : "none";
  std::size_t label_files = 0;
  for (const Timestamp s : stamps) {
    set.scan_paths.push_back(fs::is_regular_file(t.scan_path_bin(s)) ? t.scan_path_bin(s) : t.scan_path_png(s));
    if (truth) set.class_paths.push_back(truth_classes_path(t.dir(), s));
    if (labels) set.class_paths.push_back(t.labels_path(s));
    label_files += labels && t.has_labels(s);
  }
  if (labels && label_files != stamps.size()) {
    throw InputError(located((dir / "velodyne_left_labels").string(), "",
                             "expected " + std::to_string(stamps.size()) + " .label files (one per scan), found " +
                                 std::to_string(label_files)));
  }
  return set;
}

RealismDataSet open_semantickitti(const fs::path& scans_dir, const fs::path& labels_dir) {
  RealismDataSet set;
  set.layout = "semantickitti";
  const std::vector<fs::path> bins = files_with(scans_dir, ".bin");
  if (bins.empty()) throw InputError(no_scans(scans_dir, "SemanticKITTI scans *.bin"));
  const std::size_t labels = files_with(labels_dir, ".label").size();
  std::size_t matched = 0;
  for (const fs::path& b : bins) {
    set.scan_paths.push_back(b.string());
    const fs::path l = labels_dir / b.filename().replace_extension(".label");
    set.class_paths.push_back(l.string());
    matched += fs::is_regular_file(l);
  }
  if (labels == 0) set.class_paths.clear();
  if (labels != 0 && (labels != bins.size() || matched != bins.size())) {
    throw InputError(located(labels_dir.string(), "",
                             "expected " + std::to_string(bins.size()) + " .label files named like the .bin scans, found " +
                                 std::to_string(labels) + " (" + std::to_string(matched) + " matching)"));
  }
  set.class_source = labels ? "labels" : "none";
  return set;
}

}  // namespace

RealismDataSet open_realism_data_set(const std::string& dir_text) {
  fs::path dir(dir_text);
  while (!dir.has_filename() && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();
  if (!fs::is_directory(dir)) {
    throw InputError(located(dir_text, "", "expected a folder of scans (RobotCar traversal or SemanticKITTI), found no such folder"));
  }
  RealismDataSet set;
  if (fs::is_directory(dir / "velodyne_left")) {
    set = open_robotcar(dir);
  } else if (fs::is_directory(dir / "velodyne")) {
    set = open_semantickitti(dir / "velodyne", dir / "labels");
  } else if (dir.filename() == "velodyne" && fs::is_directory(dir.parent_path() / "labels")) {
    set = open_semantickitti(dir, dir.parent_path() / "labels");
  } else if (!files_with(dir, ".bin").empty()) {
    set = open_semantickitti(dir, dir);
  } else {
    throw InputError(no_scans(dir, "scans: velodyne_left/ (RobotCar), velodyne/ + labels/ or *.bin (SemanticKITTI)"));
  }
  set.name = dir.filename().string();
  set.dir = dir_text;
  return set;
}

void read_realism_scan(const RealismDataSet& set, std::size_t k, std::vector<Eigen::Vector3f>* points_sensor,
                       std::vector<RealismClass>* classes, std::vector<std::uint32_t>* ids) {
  const std::string& path = set.scan_paths.at(k);
  if (set.layout == "semantickitti") {
    *points_sensor = read_semantickitti_bin(path).points_sensor;
  } else {
    *points_sensor = fs::path(path).extension() == ".png" ? read_velodyne_png(path).points_sensor : read_velodyne_bin(path).points_sensor;
  }
  classes->clear();
  if (ids) ids->clear();
  if (set.class_paths.empty()) return;
  const std::size_t n = points_sensor->size();
  classes->reserve(n);
  if (set.class_source == "truth") {
    ScanTruth truth = read_scan_truth(set.class_paths[k], n);
    for (const std::uint8_t c : truth.classes) classes->push_back(static_cast<RealismClass>(c));
    if (ids) *ids = std::move(truth.ids);
  } else {
    std::vector<std::uint32_t> labels = read_labels(set.class_paths[k], n);
    for (const std::uint32_t l : labels) classes->push_back(realism_class_of_label(l));
    if (ids) {
      for (std::uint32_t& l : labels) l &= 0xFFFFu;
      *ids = std::move(labels);
    }
  }
}

}  // namespace steadymap
