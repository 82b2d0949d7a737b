// The pcd reader behind Source (source.h, CONVENTIONS §2.2): a folder of PCD scans (PCL's reader
// in pcd_io.cc: ascii, binary, binary_compressed; fields x y z, optional intensity and label, z up),
// poses from each file's VIEWPOINT or a TUM file, stamps from times.txt or 0.1 s apart.
#include <filesystem>

#include "source_scan_files.h"
#include "steadymap/converters/source.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

using detail::evenly_spaced;
using detail::files_with_extension;
using detail::to_z_down;
using detail::z_up_scan;

bool is_file(const fs::path& p) { return fs::is_regular_file(p); }

fs::path pcd_folder(const fs::path& dir) {
  return files_with_extension(dir, ".pcd").empty() && !files_with_extension(dir / "pcd", ".pcd").empty() ? dir / "pcd" : dir;
}

class PcdSource final : public detail::ScanFileSource {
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
      poses_name_ = "TUM " + o.poses_tum;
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
      poses_name_ = "VIEWPOINT";
      poses_used_ = "VIEWPOINT of each PCD in " + folder.string() + " (z up, converted to z down)" +
                    (is_file(times) ? ", stamps from " + times : ", no times.txt: scan i at i·" + std::to_string(o.scan_period_s) + " s");
    }
    poses_ = SensorTrajectory(to_z_down(stamps_, T, folder.string()), Eigen::Isometry3d::Identity());
    has_poses_ = true;
  }
  std::string format() const override { return "pcd"; }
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

bool is_pcd(const std::string& path) { return !files_with_extension(pcd_folder(path), ".pcd").empty(); }

std::unique_ptr<Source> open_pcd(const std::string& path, const SourceOptions& options) {
  if (!fs::is_directory(path)) throw InputError(located(path, "", "expected a traversal folder, found none"));
  return std::make_unique<PcdSource>(path, options);
}

}  // namespace

SourceFormat pcd_source_format() {
  return {"pcd", "pcd (*.pcd with VIEWPOINT)", "a PCD folder (*.pcd here or in pcd/)", is_pcd, open_pcd};
}

}  // namespace steadymap
