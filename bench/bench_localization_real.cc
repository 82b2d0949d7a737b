// bench_localization --map MAP.h5 --traversal DIR --reference GT.tum: the localisation benchmark on
// a real traversal, set up as `steadymap localize` sets it up (pipeline/src/localize_job.cc):
//  - world frame: the map's georeference (paper eq. 3);
//  - odometry T_world_velo(t) = T_world_ins(t) · T_ins_velo from gps/ins.csv (--odometry ins); a
//    traversal without ins.csv (the RobotCar sample) can use the reference's increments with a
//    systematic error instead (--odometry reference: translation × (1 + odo_scale_error), yaw +
//    odo_yaw_bias · dt), the toy world's drifting odometry;
//  - each sweep motion-compensated with that odometry into the Velodyne frame at its stamp, as the
//    localize job does (deskew_to_scan_stamp; MapperConfig defaults: deskew, 0.05 s sweep);
//  - the filter's vehicle frame is the Velodyne frame; all points are used (method baseline);
//  - NDT-MCL: NdtMclConfig defaults, Gaussian start at the reference's pose at the first scan with
//    GaussianInit{} (σ 1 m, 0.1 rad: the CLI's --init gaussian).
// PCL NDT tracks scan-to-map: target = the map's cell means (the same map information NDT-MCL
// sees, static-only for a static map), scans voxel-filtered (--pcl-leaf), guess = previous
// estimate × odometry increment, starting at the same reference pose.
// ATE: RMSE of ‖t_est − t_ref‖ (and its horizontal part) over the estimates whose stamp the
// reference covers, the reference interpolated at the estimate's stamp (as `steadymap evaluate`).
#include "bench_localization_real.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "steadymap/converters/traversal.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/converters/sensor_trajectory.h"

namespace steadymap::bench {
namespace {

using Clock = std::chrono::steady_clock;

/// Odometry of the Velodyne, T_world_velo(t) (clamped to its span), and where it comes from.
struct Odometry {
  SensorTrajectory T_world_velo;
  std::string source;
};

/// The INS odometry in the map's world frame (as the localize job reads it).
Odometry ins_velo_odometry(const Traversal& t, const WorldFrame& world, const std::string& extrinsics_dir) {
  if (!t.has_ins()) {
    throw InputError(located(t.ins_path(), "", "--odometry ins: expected the INS odometry (gps/ins.csv), found no file"));
  }
  return {ins_odometry(t, world, extrinsics_dir), "INS " + t.ins_path()};
}

/// The reference's own increments with a systematic error (translation × (1 + scale_error), yaw +
/// yaw_bias_per_s · dt), chained from the reference's first pose: T_world_velo.
Odometry drifting_reference_odometry(const Trajectory& reference, const Options& opt) {
  const std::vector<StampedPose>& ref = reference.poses();
  std::vector<StampedPose> out{ref.front()};
  for (std::size_t i = 1; i < ref.size(); ++i) {
    Eigen::Isometry3d d = ref[i - 1].T_world_body.inverse() * ref[i].T_world_body;
    const double dt_s = 1e-6 * static_cast<double>(ref[i].stamp_us - ref[i - 1].stamp_us);
    d.translation() *= 1.0 + opt.odo_scale_error;
    d.linear() = d.linear() * Eigen::AngleAxisd(opt.odo_yaw_bias * dt_s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back({ref[i].stamp_us, out.back().T_world_body * d});
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "reference increments, translation x %.3f, yaw %+.4f rad/s (%s)", 1.0 + opt.odo_scale_error,
                opt.odo_yaw_bias, opt.reference.c_str());
  return {SensorTrajectory(Trajectory(std::move(out), "drifting reference"), Eigen::Isometry3d::Identity()), buf};
}

Odometry odometry_of(const Options& o, const Traversal& t, const WorldFrame& world, const Trajectory& reference) {
  const bool ins = o.odometry == "ins" || (o.odometry == "auto" && t.has_ins());
  if (ins) return ins_velo_odometry(t, world, o.extrinsics);
  if (o.odometry == "reference" || o.odometry == "auto") return drifting_reference_odometry(reference, o);
  throw InputError("--odometry: expected auto, ins or reference, found '" + o.odometry + "'");
}

/// Every scan of the run, read and deskewed once, with the odometry and reference at its stamp.
struct Drive {
  std::vector<Timestamp> stamps;
  std::vector<std::vector<Eigen::Vector3f>> points_velo;  ///< Deskewed, Velodyne frame at the stamp.
  std::vector<Eigen::Isometry3d> T_world_velo_odo;        ///< Odometry at each stamp.
  Eigen::Isometry3d T_world_velo0 = Eigen::Isometry3d::Identity();  ///< Reference at the first stamp.
  std::size_t skipped = 0;  ///< Scans outside the odometry's or the reference's span.
  std::size_t points = 0;
  /// T_prev_curr between scans k − 1 and k (Velodyne frame).
  Eigen::Isometry3d increment(std::size_t k) const { return T_world_velo_odo[k - 1].inverse() * T_world_velo_odo[k]; }
};

/// The scan's points in the Velodyne frame at its stamp, motion compensated with the odometry.
std::vector<Eigen::Vector3f> deskewed(const VelodyneScan& scan, const Odometry& odometry, const Options& o,
                                      SweepTiming* timing) {
  if (!o.deskew) return scan.points_sensor;
  std::vector<Eigen::Vector3f> points;
  deskew_to_scan_stamp(scan, odometry.T_world_velo, o.scan_period_s, timing, &points);
  return points;
}

Drive read_drive(const Options& o, const Traversal& t, const Odometry& odometry, const Trajectory& reference) {
  Drive d;
  SweepTiming timing;
  for (Timestamp s : t.velodyne_stamps()) {
    if (!odometry.T_world_velo.covers(s) || !reference.covers(s)) {
      ++d.skipped;
      continue;
    }
    if (o.scans && d.stamps.size() >= o.scans) break;
    const VelodyneScan scan = t.read_scan(s);
    d.stamps.push_back(s);
    d.points_velo.push_back(deskewed(scan, odometry, o, &timing));
    d.T_world_velo_odo.push_back(odometry.T_world_velo.T_world_sensor(s));
    d.points += scan.size();
  }
  if (d.stamps.empty()) {
    throw InputError(located(t.velodyne_timestamps_path(), "", "expected scans within the odometry's and the reference's time span, found none"));
  }
  reference.at(d.stamps.front(), &d.T_world_velo0);
  return d;
}

/// ATE of the estimates against the reference interpolated at their stamps.
void score(const std::vector<StampedPose>& estimates, const Trajectory& reference, Row* row) {
  double sum = 0.0, sum_xy = 0.0;
  row->associated = 0;
  for (const StampedPose& e : estimates) {
    Eigen::Isometry3d T_ref;
    if (!reference.at(e.stamp_us, &T_ref)) continue;
    const Eigen::Vector3d err = e.T_world_body.translation() - T_ref.translation();
    sum += err.squaredNorm();
    sum_xy += err.head<2>().squaredNorm();
    ++row->associated;
  }
  row->scans = estimates.size();
  if (row->associated == 0) return;
  row->ate = std::sqrt(sum / static_cast<double>(row->associated));
  row->ate_xy = std::sqrt(sum_xy / static_cast<double>(row->associated));
}

template <typename Step>
void time_step(Row* row, Step step) {
  const auto w0 = Clock::now();
  const double c0 = process_cpu_ms();
  step();
  row->timing.cpu_ms.push_back(process_cpu_ms() - c0);
  row->timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
}

Row run_mcl(const Options& o, const Drive& d, const Trajectory& reference, std::size_t particles, bool refine) {
  NdtMclConfig config;
  config.refinement.enabled = refine;
  config.num_particles = particles;
  config.num_threads = o.threads;
  config.measurement.max_scan_cells = o.max_cells;
  NdtMcl mcl(config, std::make_shared<NdtMapView>(o.map, config.map));  // a fresh map cache per run
  mcl.initialize_gaussian(d.T_world_velo0, GaussianInit{});
  Row row;
  row.method = "ndt-mcl " + std::to_string(particles) + " particles, " + std::to_string(o.threads) + " threads, " +
               std::to_string(o.max_cells) + " cells" + (refine ? ", refined" : "");
  row.particles = particles;
  std::vector<StampedPose> estimates;
  for (std::size_t k = 0; k < d.stamps.size(); ++k) {
    LocalizationResult r;
    time_step(&row, [&] {
      if (k > 0) mcl.predict(d.increment(k));
      r = mcl.update(d.points_velo[k]);
    });
    estimates.push_back({d.stamps[k], r.T_world_vehicle});
    row.lost += r.status == LocalizationStatus::kLost;
  }
  score(estimates, reference, &row);
  return row;
}

Row run_pcl(const Options& o, const Drive& d, const Trajectory& reference, const std::vector<Eigen::Vector3f>& target,
            double resolution) {
  PclNdtSettings settings;
  settings.resolution = resolution;
  settings.source_leaf = o.pcl_leaf;
  PclNdt ndt(target, settings);
  Row row;
  row.method = "pcl ndt " + pcl_label(settings);
  row.is_pcl = true;
  std::vector<StampedPose> estimates;
  Eigen::Isometry3d T_world_velo = d.T_world_velo0;
  for (std::size_t k = 0; k < d.stamps.size(); ++k) {
    if (k > 0) T_world_velo = T_world_velo * d.increment(k);  // previous estimate × odometry increment
    time_step(&row, [&] { T_world_velo = ndt.align(d.points_velo[k], T_world_velo); });
    estimates.push_back({d.stamps[k], T_world_velo});
  }
  score(estimates, reference, &row);
  return row;
}

void print_setup(const Options& o, const Traversal& t, const Drive& d, const Odometry& odometry, const ArchiveMetadata& m) {
  std::printf("traversal %s: %zu scans (%zu outside the odometry / reference span), %.0f points per scan, %s\n",
              t.name().c_str(), d.stamps.size(), d.skipped, static_cast<double>(d.points) / d.stamps.size(),
              o.deskew ? "deskewed" : "not deskewed");
  std::printf("map %s: voxel %.2f m, UTM %s; odometry: %s\n", o.map.c_str(), m.voxel_size, m.georeference.utm_zone.c_str(),
              odometry.source.c_str());
  std::printf("reference %s; real-time factor at %.0f Hz (period %.1f ms)\n", o.reference.c_str(), o.rate_hz, 1e3 / o.rate_hz);
}

}  // namespace

int run_real_traversal(const Options& o) {
  const ArchiveMetadata metadata = ArchiveReader(o.map).metadata();
  const Traversal traversal(o.traversal);
  const Trajectory reference = read_tum(o.reference);
  const Odometry odometry = odometry_of(o, traversal, world_frame_of_map(metadata, o.map), reference);
  const Drive drive = read_drive(o, traversal, odometry, reference);
  print_setup(o, traversal, drive, odometry, metadata);

  std::vector<Row> rows;
  for (std::size_t n : o.particles) {
    for (std::size_t refine : o.refine) rows.push_back(run_mcl(o, drive, reference, n, refine != 0));
  }
  if (o.pcl) {
    const std::vector<Eigen::Vector3f> target = map_cell_means(o.map);
    std::printf("PCL target: %zu map cell means\n", target.size());
    for (double res : o.pcl_resolutions) rows.push_back(run_pcl(o, drive, reference, target, res));
  }
  report(rows, o);
  return 0;
}

}  // namespace steadymap::bench
