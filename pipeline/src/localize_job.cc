// The `steadymap localize` job: map + traversal (+ reference) → TUM estimates (+ ATE).
#include "steadymap/pipeline/localize_job.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>
#include <sstream>
#include <thread>

#include "steadymap/converters/source.h"
#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/error.h"
#include "steadymap/formats/tum.h"
#include "steadymap/inspectors/evaluation.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/map_distance.h"
#include "steadymap/pipeline/mapper_config.h"
#include "steadymap/converters/sensor_trajectory.h"
#include "scan_queue.h"

namespace steadymap {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.141592653589793;
constexpr Timestamp kGapUs = 500000;  ///< INS samples further apart than this: an odometry gap.

/// The sensor's odometry: a RobotCar traversal's INS, T_world_velo(t) = T_world_ins(t) · T_ins_velo;
/// for other sources --odometry FILE.tum, else the poses with noise (odometry_noise.h).
SensorTrajectory read_odometry(const LocalizeOptions& o, const Source& source, const NdtMapView& map, std::string* used) {
  if (const Traversal* t = source.robotcar()) {
    if (!t->has_ins()) throw InputError(located(t->ins_path(), "", "localize needs the INS odometry (gps/ins.csv), found no file"));
    *used = "INS";
    return ins_odometry(*t, world_frame_of_map(map.metadata(), o.map), o.extrinsics);
  }
  if (!o.odometry.empty()) {
    *used = "odometry " + o.odometry;
    return SensorTrajectory(read_tum(o.odometry), Eigen::Isometry3d::Identity());
  }
  if (!source.has_poses()) {
    throw InputError(located(source.dir(), "", "localize needs odometry: --odometry FILE.tum, or sensor poses to derive it from, found neither"));
  }
  *used = "odometry from the poses with noise";
  return SensorTrajectory(odometry_from_poses(source.poses(), source.stamps(), o.odometry_noise), Eigen::Isometry3d::Identity());
}

/// The method's labels for the scans: refused naming the reason when some scan has none.
TraversalLabels method_labels(const LocalizeOptions& o, const std::shared_ptr<const Source>& t, const std::vector<Timestamp>& stamps,
                              const MapperConfig& mapper) {
  if (!needs_labels(o.method)) return {};
  const TraversalLabels labels = resolve_labels(o.labels, t, stamps, mapper.auto_labels);
  if (!labels.complete()) {
    const char* uses = o.method == LocalizeMethod::kFiltered ? " uses the labelled dynamic filter" : " uses the semantic filter";
    const std::string need = std::string("method ") + to_string(o.method) + uses + " and needs a label per scan";
    throw InputError(located(labels.kind == TraversalLabels::Kind::kFiles ? labels.examples.front() : t->dir(), "",
                             labels.why_incomplete(stamps.size(), need)));
  }
  return labels;
}

/// Scan stamps with odometry from the start-th one on, at most max_scans; *skipped counts those
/// outside the INS span.
std::vector<Timestamp> usable_stamps(const Source& t, const SensorTrajectory& odo, std::uint64_t start,
                                     std::uint64_t max_scans, std::uint64_t* skipped) {
  std::vector<Timestamp> out;
  std::uint64_t usable = 0;
  for (Timestamp s : t.stamps()) {
    if (!odo.covers(s)) {
      ++*skipped;
      continue;
    }
    if (usable++ < start) continue;
    if (max_scans && out.size() >= max_scans) break;
    out.push_back(s);
  }
  if (out.empty() && usable > 0) {
    throw InputError("--start-scan: expected less than the " + std::to_string(usable) +
                     " scans within the odometry's time span, found " + std::to_string(start));
  }
  if (out.empty()) throw InputError(located(t.dir(), "scan stamps", "no scan lies within the odometry's time span"));
  return out;
}

/// The points of a scan in the sensor frame at the scan stamp (motion compensated with the
/// odometry when the mapper config says deskew, as the map was built).
class SweepCompensator {
 public:
  SweepCompensator(const MapperConfig& mapper, bool compensated) : mapper_(mapper), compensated_(compensated) {}
  const std::vector<Eigen::Vector3f>& apply(const VelodyneScan& scan, const SensorTrajectory& odometry) {
    if (!mapper_.deskew || compensated_) return scan.points_sensor;
    deskew_to_scan_stamp(scan, odometry, mapper_.scan_period, &timing_, &points_);
    return points_;
  }

 private:
  const MapperConfig& mapper_;
  bool compensated_ = false;  ///< The source's scans are motion compensated already (kitti, pcd).
  SweepTiming timing_;
  std::vector<Eigen::Vector3f> points_;
};

/// The method's points of one scan (sensor frame): the scan's labels (labels.h) into the MethodFilter.
class PointSelector {
 public:
  PointSelector(LocalizeMethod method, const MapperConfig& mapper, const TraversalLabels& labels)
      : filter_(method, mapper.partition,
                method == LocalizeMethod::kBaseline || mapper.label_table.empty() ? LabelTable::semantickitti()
                                                                                  : LabelTable::load(mapper.label_table)) {
    if (needs_labels(method)) labels_ = std::make_unique<ScanLabels>(labels, mapper);
  }
  /// points_velo: the scan's points (deskewed, file order) in the Velodyne frame at its stamp.
  const std::vector<Eigen::Vector3f>& select(const VelodyneScan& scan, const std::vector<Eigen::Vector3f>& points_velo,
                                             const Eigen::Isometry3d& T_world_velo) {
    if (labels_) labels_->read(scan.stamp_us, scan.size(), points_velo, T_world_velo, &scan_labels_);
    return filter_.select(scan.stamp_us, points_velo, T_world_velo, labels_ ? &scan_labels_ : nullptr);
  }

 private:
  MethodFilter filter_;
  std::unique_ptr<ScanLabels> labels_;
  std::vector<std::uint32_t> scan_labels_;
};

/// One scan as the filter takes it: the method's points, prepared on the thread beside the filter.
struct SelectedScan {
  std::size_t k = 0;            ///< Index into the usable stamps.
  std::size_t points_total = 0;  ///< Points of the scan before the method's selection.
  std::vector<Eigen::Vector3f> points_velo;  ///< The method's points, Velodyne frame at the scan stamp.
  double prepare_seconds = 0.0;
};

void count_status(LocalizationStatus s, LocalizeSummary* summary) {
  summary->tracking += s == LocalizationStatus::kTracking;
  summary->lost += s == LocalizationStatus::kLost;
  summary->initializing += s == LocalizationStatus::kInitializing;
}

void evaluate(const LocalizeOptions& o, const Trajectory& estimate, LocalizeSummary* summary) {
  if (o.reference.empty()) return;
  const EvaluationResult e = evaluate_trajectory(estimate, read_tum(o.reference));
  summary->has_evaluation = true;
  summary->ate_rmse = e.ate_rmse;
  summary->ate_rmse_converged = e.ate_rmse_converged;
  summary->converged = e.converged;
  summary->convergence_time = e.convergence_time;
  summary->associated = e.associated;
  const std::size_t from = e.errors.size() - e.errors.size() / 4;
  double sum = 0.0;
  for (std::size_t i = from; i < e.errors.size(); ++i) sum += e.errors[i] * e.errors[i];
  summary->ate_rmse_last_quarter = e.errors.size() > from ? std::sqrt(sum / static_cast<double>(e.errors.size() - from)) : 0.0;
}

}  // namespace

LocalizeConfig effective_localize_config(const LocalizeOptions& o) {
  LocalizeConfig config = o.config.empty() ? LocalizeConfig{} : load_localize_config(o.config);
  if (o.particles) config.mcl.num_particles = o.particles;
  if (o.threads) config.mcl.num_threads = o.threads;
  if (o.seed_given) config.mcl.seed = o.seed;
  return config;
}

namespace {

/// Everything one run needs, set up from the options.
struct Job {
  explicit Job(const LocalizeOptions& o)
      : config(effective_localize_config(o)),
        mapper(config.mapper_yaml.empty() ? MapperConfig{} : parse_mapper_config(config.mapper_yaml, o.config)),
        source(open_source(o.traversal, o.source)) {
    map = std::make_shared<NdtMapView>(o.map, config.mcl.map);
    odometry = read_odometry(o, *source, *map, &odometry_used);
  }
  LocalizeConfig config;
  MapperConfig mapper;
  std::shared_ptr<const Source> source;
  std::string odometry_used;
  std::shared_ptr<NdtMapView> map;
  SensorTrajectory odometry;
};

/// ±init_extent around T0 in xy; yaw all of [0, 2π) or ±init_yaw_extent around T0's yaw.
UniformInit uniform_init(const LocalizeOptions& o, const Eigen::Isometry3d& T0) {
  UniformInit u{o.init_extent};
  if (o.init_yaw_extent < kPi) {
    const double yaw0 = std::atan2(T0.linear()(1, 0), T0.linear()(0, 0));
    u.yaw_min = yaw0 - o.init_yaw_extent;
    u.yaw_max = yaw0 + o.init_yaw_extent;
  }
  return u;
}

/// The paper's start: around the known initial pose (the reference's, else the INS').
void initialise(const LocalizeOptions& o, const Job& job, Timestamp first, NdtMcl* mcl, LocalizeSummary* summary) {
  Eigen::Isometry3d T0 = job.odometry.T_world_sensor(first);
  summary->init_pose_source = job.odometry_used;
  if (!o.reference.empty() && read_tum(o.reference).at(first, &T0)) summary->init_pose_source = "reference " + o.reference;
  summary->start_distance_to_map = distance_to_nearest_cell(o.map, T0.translation().head<2>());
  if (o.init == "gaussian") mcl->initialize_gaussian(T0);
  else if (o.init == "uniform") mcl->initialize_uniform(T0, uniform_init(o, T0));
  else throw InputError("--init: expected uniform or gaussian, found " + quote_input(o.init));
}

/// The scans in the order the vehicle sees them: all of them, or with `skip` scans cut out at
/// `at` (a kidnapped vehicle: carried ahead while the odometry reports one ordinary step).
std::vector<std::size_t> scan_order(std::size_t n, std::uint64_t at, std::uint64_t skip) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k) {
    if (skip == 0 || k < at || k >= at + skip) order.push_back(k);
  }
  return order;
}

/// One line of the --log CSV.
void log_line(std::ostream& out, Timestamp stamp, const LocalizationResult& r, std::size_t points, double ms) {
  out << stamp << ',' << to_string(r.status) << ',' << r.pose.x << ',' << r.pose.y << ',' << r.pose.yaw << ','
      << std::sqrt(r.covariance(0, 0) + r.covariance(1, 1)) << ',' << std::sqrt(r.covariance(2, 2)) << ','
      << r.match_fraction << ',' << r.scan_cells << ',' << points << ',' << ms << ",\"" << r.message << "\"\n";
}

/// Why the localisation did not work, or "" (see LocalizeSummary::failure).
std::string localisation_failure(const LocalizeSummary& s) {
  std::string why;
  auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
  if (s.tracking == 0) add("it never converged (no scan reached tracking)");
  else if (s.final_status == to_string(LocalizationStatus::kLost)) add("it ended lost");
  char distance[96];
  std::snprintf(distance, sizeof distance, "the start is %.1f m from the nearest map cell", s.start_distance_to_map);
  if (s.start_distance_to_map > kOutsideMapDistance) add(std::string(distance) + ", outside the map");
  else if (!why.empty()) add(distance);
  return why;
}

}  // namespace

LocalizeSummary run_localize(const LocalizeOptions& o, const LocalizeProgressFn& progress) {
  const auto start = Clock::now();
  Job job(o);
  LocalizeSummary summary;
  const std::vector<Timestamp> stamps = usable_stamps(*job.source, job.odometry, o.start_scan, o.max_scans,
                                                     &summary.scans_without_odometry);
  PointSelector selector(o.method, job.mapper, method_labels(o, job.source, stamps, job.mapper));
  SweepCompensator compensator(job.mapper, job.source->motion_compensated());
  NdtMcl mcl(job.config.mcl, job.map);
  initialise(o, job, stamps.front(), &mcl, &summary);
  const std::vector<std::size_t> order = scan_order(stamps.size(), o.kidnap_at, o.kidnap_skip);
  std::vector<StampedPose> estimates;
  std::ostringstream log;
  log << "stamp_us,status,x,y,yaw,sd_xy,sd_yaw,match,scan_cells,points,filter_ms,message\n";
  LocalizationStatus previous = LocalizationStatus::kInitializing;
  // A thread of its own reads, deskews, labels and partitions the scans, in order, while this one
  // runs the filter on the previous ones (the partition uses the odometry, never the estimate).
  ScanQueue<SelectedScan> queue(4);
  std::thread producer([&] {
    queue.produce(
        [&](std::uint64_t i, SelectedScan* out) {
          const auto p0 = Clock::now();
          const std::size_t k = order[i];
          const VelodyneScan scan = job.source->read_scan(stamps[k]);
          const Eigen::Isometry3d T_odo = job.odometry.T_world_sensor(stamps[k]);
          out->k = k;
          out->points_total = scan.size();
          out->points_velo = selector.select(scan, compensator.apply(scan, job.odometry), T_odo);
          out->prepare_seconds = std::chrono::duration<double>(Clock::now() - p0).count();
        },
        0, order.size());
  });
  JoinOnExit<SelectedScan> join(&queue, &producer);
  SelectedScan selected;
  for (std::size_t i = 0; queue.pop(&selected); ++i) {
    const std::size_t k = selected.k;
    const std::vector<Eigen::Vector3f>& points = selected.points_velo;
    summary.points += selected.points_total;
    summary.points_kept += points.size();
    summary.prepare_seconds += selected.prepare_seconds;
    const auto f0 = Clock::now();
    if (i > 0) {  // T_prev_curr in the Velodyne frame; after a kidnapping one ordinary step
      const std::size_t prev = order[i - 1], next = k == prev + 1 ? k : prev + 1;
      summary.odometry_gaps += job.odometry.gap_between(stamps[prev], stamps[next], kGapUs);
      mcl.predict(job.odometry.T_world_sensor(stamps[prev]).inverse() * job.odometry.T_world_sensor(stamps[next]));
    }
    const LocalizationResult r = mcl.update(points);
    const double ms = 1e3 * std::chrono::duration<double>(Clock::now() - f0).count();
    summary.filter_seconds += 1e-3 * ms;
    estimates.push_back({stamps[k], r.T_world_vehicle});
    count_status(r.status, &summary);
    summary.lost_episodes += r.status == LocalizationStatus::kLost && previous != LocalizationStatus::kLost;
    previous = r.status;
    if (!o.log.empty()) log_line(log, stamps[k], r, points.size(), ms);
    if (progress) {
      progress({i + 1, order.size(), std::chrono::duration<double>(Clock::now() - start).count(), to_string(r.status),
                r.match_fraction});
    }
  }
  join.finish();  // rethrows an error of the scan preparation
  summary.final_status = to_string(previous);
  const Trajectory estimate(std::move(estimates), o.output);
  summary.scans = order.size();
  evaluate(o, estimate, &summary);  // before any output: a failed evaluation leaves nothing behind
  summary.failure = localisation_failure(summary);
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (o.strict && !summary.failure.empty()) return summary;
  write_tum(o.output, estimate);
  try {
    if (!o.log.empty()) write_text_atomically(o.log, [&](std::ostream& out) { out << log.str(); });
  } catch (...) {
    std::remove(o.output.c_str());  // ours: written just above
    throw;
  }
  summary.written = true;
  return summary;
}

}  // namespace steadymap
