// The robotcar reader behind Source (source.h, CONVENTIONS §1): an Oxford Radar RobotCar traversal
// folder (traversal.h). Its poses: the radar ground truth aligned to its UTM odometry with Ceres
// (align_ground_truth, ground_truth.h), the simulator's truth/poses_velodyne.tum, or the INS; its
// odometry: the INS. Both in a reference traversal's world frame (paper eq. 3).
#include <cstdio>
#include <filesystem>

#include "steadymap/converters/extrinsics.h"
#include "steadymap/converters/ground_truth.h"
#include "steadymap/converters/radar_odometry.h"
#include "steadymap/converters/source.h"
#include "steadymap/converters/traversal.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"

namespace fs = std::filesystem;

namespace steadymap {
namespace {

std::string fixed(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

/// align-gt's report of the fit, one line per item.
std::string report(const GroundTruthResult& r) {
  const WorldFrame& w = r.world;
  const AlignmentResult& a = r.alignment;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "world frame     %s (UTM %s, origin N %.3f E %.3f D %.3f)\n"
                "extrinsics      %s\n"
                "odometry        %s %s (%zu samples, %zu INS rows not INS_SOLUTION_GOOD left out)\n"
                "pairs           %zu\n"
                "rmse            %.3f m (initial %.3f m, %s after %d iterations)\n"
                "T_world_G       x %.3f m  y %.3f m  yaw %.5f rad  z %.3f m\n",
                w.source.c_str(), w.utm_zone.c_str(), w.origin_ned.x(), w.origin_ned.y(), w.origin_ned.z(), r.extrinsics.source.c_str(),
                to_string(r.odometry), r.odometry_file.c_str(), r.odometry_samples, r.ins_not_good, a.num_pairs, a.rmse_m, a.initial_rmse_m,
                a.converged ? "converged" : "NOT converged", a.iterations, a.T_world_G.x, a.T_world_G.y, a.T_world_G.yaw, a.z_world_m);
  return buf;
}

class RobotCarSource final : public Source {
 public:
  explicit RobotCarSource(const std::string& dir) : Source(dir), t_(dir) {}
  std::string format() const override { return "robotcar"; }
  const std::vector<Timestamp>& stamps() const override { return t_.velodyne_stamps(); }
  VelodyneScan read_scan(Timestamp stamp) const override { return t_.read_scan(stamp); }
  std::string scan_path(Timestamp stamp) const override {
    return fs::is_regular_file(t_.scan_path_bin(stamp)) ? t_.scan_path_bin(stamp) : t_.scan_path_png(stamp);
  }
  std::string sensor_frame() const override { return "velodyne_left"; }
  std::string labels_path(Timestamp stamp) const override { return t_.labels_path(stamp); }
  bool has_labels(Timestamp stamp) const override { return t_.has_labels(stamp); }
  std::vector<std::uint32_t> read_scan_labels(Timestamp stamp, std::size_t n) const override { return t_.read_scan_labels(stamp, n); }
  std::string label_file_name(Timestamp stamp) const override { return std::to_string(stamp) + ".label"; }
  bool georeferenced() const override { return true; }
  WorldFrame world_frame() const override { return world_frame_of(t_); }
  bool has_odometry() const override { return t_.has_ins(); }

  SourcePoses ground_truth(const PoseOptions& o) const override {
    switch (o.poses) {
      case PoseSource::kTruth: return truth();
      case PoseSource::kIns: {
        SourcePoses p = odometry(o);
        p.max_gap_us = o.max_gap_us;
        return p;
      }
      case PoseSource::kGroundTruth: return o.relative_only ? chained(o) : aligned(o);
      case PoseSource::kGps:
      case PoseSource::kAuto: break;
    }
    throw InputError(located(dir(), "", std::string("--poses ") + to_string(o.poses) + ": expected 'gt', 'truth' or 'ins' for a RobotCar traversal"));
  }

  SourcePoses odometry(const PoseOptions& o) const override {
    std::size_t not_good = 0;
    SourcePoses p;
    p.trajectory = ins_odometry(t_, world(o), o.extrinsics_dir, &not_good);
    p.name = "INS";
    p.description = "INS " + t_.ins_path() + " (" + std::to_string(not_good) + " rows not INS_SOLUTION_GOOD left out)";
    p.sensor = "velodyne";
    p.report = "poses           " + p.description + "\n";
    return p;
  }

 private:
  /// The world the poses are placed in: the one asked for, else this traversal's own.
  WorldFrame world(const PoseOptions& o) const {
    if (!o.world) return world_frame();
    if (o.world->utm_zone.empty()) {
      throw InputError(located(dir(), "", "a RobotCar traversal needs a RobotCar world frame (--world-from a RobotCar traversal), found " + o.world->source));
    }
    return *o.world;
  }

  SourcePoses truth() const {
    const std::string tum = dir() + "/truth/poses_velodyne.tum";
    if (!fs::exists(tum)) throw InputError(located(tum, "", "--poses truth needs the simulator's truth poses; this traversal has none (use --poses gt)"));
    SourcePoses p;
    p.trajectory = SensorTrajectory(read_tum(tum), Eigen::Isometry3d::Identity());
    p.name = "truth";
    p.description = "truth: " + tum + " (simulator, exact 6-DoF)";
    p.sensor = "velodyne";
    p.report = "poses           " + p.description + "\n";
    return p;
  }

  /// The chained ground truth in its own frame G: the scans' relative placement, no alignment.
  SourcePoses chained(const PoseOptions& o) const {
    SourcePoses p;
    p.trajectory = SensorTrajectory(chain_radar_odometry(t_.read_radar_odometry()), load_extrinsics(dir(), o.extrinsics_dir).T_radar_velo());
    p.name = "chained ground truth";
    p.description = "the chained radar ground truth " + t_.radar_odometry_path() + " (its own frame, not aligned)";
    p.sensor = "velodyne";
    p.report = "poses           " + p.description + "\n";
    return p;
  }

  SourcePoses aligned(const PoseOptions& o) const {
    const GroundTruthResult r = align_ground_truth(t_, world(o), o);
    SourcePoses p;
    p.trajectory = SensorTrajectory(r.T_world_radar, r.extrinsics.T_radar_velo());
    p.name = "gt";
    const bool ins = r.odometry == PoseSource::kIns;
    p.description = std::string("gt: align-gt (radar ground truth, SE(2)") + (ins ? " with INS z, roll, pitch" : "") + ", aligned to " +
                    to_string(r.odometry) + " odometry, RMSE " + fixed("%.3f", r.alignment.rmse_m) + " m over " +
                    std::to_string(r.alignment.num_pairs) + " pairs; extrinsics " + r.extrinsics.source + ")";
    p.sensor = "velodyne";
    p.report = report(r);
    if (!r.alignment.converged) p.failure = "the Ceres fit did not converge: " + r.alignment.message;
    return p;
  }

  Traversal t_;
};

bool is_robotcar(const std::string& path) {
  const fs::path root(path);
  if (!fs::is_directory(root)) return false;
  if (fs::is_regular_file(root / "velodyne_left.timestamps") || fs::is_directory(root / "velodyne_left")) return true;
  // RobotCar logs without scans (ground truth or GPS only): the RobotCar reader names what is missing
  return fs::is_directory(root / "gt") || fs::is_directory(root / "gps");
}

std::unique_ptr<Source> open_robotcar(const std::string& path, const SourceOptions& options) {
  if (!fs::is_directory(path)) throw InputError(located(path, "", "expected a traversal folder, found none"));
  if (!options.poses_tum.empty()) {
    throw InputError(located(options.poses_tum, "", "a TUM pose file is for kitti and pcd sources; " + path + " is a RobotCar traversal"));
  }
  return std::make_unique<RobotCarSource>(path);
}

}  // namespace

SourceFormat robotcar_source_format() {
  return {"robotcar", "robotcar", "a RobotCar traversal (velodyne_left.timestamps or velodyne_left/)", is_robotcar, open_robotcar};
}

}  // namespace steadymap
