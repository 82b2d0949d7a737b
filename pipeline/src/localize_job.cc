// The `steadymap localize` job: map + traversal (+ reference) → TUM estimates (+ ATE).
#include "steadymap/pipeline/localize_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "steadymap/converters/source.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/formats/core/trajectory_metrics.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/map_distance.h"
#include "steadymap/pipeline/scan_config.h"
#include "steadymap/converters/sensor_trajectory.h"
#include "scan_queue.h"

namespace steadymap {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.141592653589793;
constexpr Timestamp kGapUs = 500000;  ///< INS samples further apart than this: an odometry gap.

/// The sensor's odometry: a RobotCar traversal's INS, T_world_velo(t) = T_world_ins(t) · T_ins_velo;
/// for other sources --odometry FILE.tum, else the poses with noise (odometry_noise.h).
SensorTrajectory read_odometry(const LocalizeOptions& o, const Source& source, const ArchiveMetadata& map, std::string* used) {
  if (source.has_odometry() || (o.odometry.empty() && source.georeferenced())) {
    PoseOptions asked;
    asked.extrinsics_dir = o.extrinsics;
    if (source.georeferenced()) asked.world = world_frame_of_map(map, o.map);
    SourcePoses odometry = source.odometry(asked);
    *used = odometry.name;
    return std::move(odometry.trajectory);
  }
  if (!o.odometry.empty()) {
    *used = "odometry " + o.odometry;
    return SensorTrajectory(read_tum(o.odometry), Eigen::Isometry3d::Identity());
  }
  if (!source.has_poses()) {
    throw InputError(located(source.dir(), "", "localize needs odometry: --odometry FILE.tum, or sensor poses to derive it from, found neither"));
  }
  *used = "odometry from the poses with noise";
  return SensorTrajectory(odometry_from_poses(source.ground_truth({}).trajectory, source.stamps(), o.odometry_noise), Eigen::Isometry3d::Identity());
}

/// The method's labels for the scans: refused naming the reason when some scan has none.
TraversalLabels method_labels(const LocalizeOptions& o, const std::shared_ptr<const Source>& t, const std::vector<Timestamp>& stamps,
                              const ScanConfig& scans) {
  if (!needs_labels(o.method)) return {};
  const TraversalLabels labels = resolve_labels(o.labels, t, stamps, scans.auto_labels);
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
/// odometry when the scan config says deskew, as the map was built).
class SweepCompensator {
 public:
  SweepCompensator(const ScanConfig& scans, bool compensated) : scans_(scans), compensated_(compensated) {}
  const std::vector<Eigen::Vector3f>& apply(const VelodyneScan& scan, const SensorTrajectory& odometry) {
    if (!scans_.deskew || compensated_) return scan.points_sensor;
    deskew_to_scan_stamp(scan, odometry, scans_.scan_period, &timing_, &points_);
    return points_;
  }

 private:
  const ScanConfig& scans_;
  bool compensated_ = false;  ///< The source's scans are motion compensated already (kitti, pcd).
  SweepTiming timing_;
  std::vector<Eigen::Vector3f> points_;
};

/// The method's points of one scan (sensor frame): the scan's labels (labels.h) into the MethodFilter.
class PointSelector {
 public:
  PointSelector(LocalizeMethod method, const ScanConfig& scans, const TraversalLabels& labels)
      : filter_(method, scans.partition,
                method == LocalizeMethod::kBaseline || scans.label_table.empty() ? LabelTable::semantickitti()
                                                                                 : LabelTable::load(scans.label_table)) {
    if (needs_labels(method)) labels_ = std::make_unique<ScanLabels>(labels, scans);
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

void evaluate(const std::optional<Trajectory>& reference, const Trajectory& estimate, LocalizeSummary* summary) {
  if (!reference) return;
  const EvaluationResult e = evaluate_trajectory(estimate, *reference);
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

/// Everything one run needs, set up from the options; each file is read once.
struct Job {
  explicit Job(const LocalizeOptions& o)
      : config(effective_localize_config(o)), source(open_source(o.traversal, o.source)), archive(o.map) {
    odometry = read_odometry(o, *source, archive->metadata(), &odometry_used);
    if (!o.reference.empty()) reference = read_tum(o.reference);
  }
  /// The filter's view of the map; the archive opened at construction moves into it.
  void open_map_view() {
    map = std::make_shared<NdtMapView>(std::move(*archive), config.mcl.map);
    archive.reset();
  }
  LocalizeConfig config;
  std::shared_ptr<const Source> source;
  std::optional<ArchiveReader> archive;  ///< Until open_map_view().
  std::string odometry_used;
  std::shared_ptr<NdtMapView> map;
  SensorTrajectory odometry;
  std::optional<Trajectory> reference;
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

/// The known initial pose (the reference's, else the odometry's) and its distance to the map.
Eigen::Isometry3d start_pose(const LocalizeOptions& o, const Job& job, Timestamp first, LocalizeSummary* summary) {
  Eigen::Isometry3d T0 = job.odometry.T_world_sensor(first);
  summary->init_pose_source = job.odometry_used;
  if (job.reference && job.reference->at(first, &T0)) summary->init_pose_source = "reference " + o.reference;
  summary->start_distance_to_map = distance_to_nearest_cell(*job.archive, T0.translation().head<2>());
  return T0;
}

/// The paper's start: around the known initial pose T0 (start_pose).
void initialise(const LocalizeOptions& o, const Eigen::Isometry3d& T0, NdtMcl* mcl) {
  if (o.init == LocalizeInit::kGaussian) mcl->initialize_gaussian(T0);
  else mcl->initialize_uniform(T0, uniform_init(o, T0));
}

/// The scans in the order the vehicle sees them: all of them, or with the kidnapping's scans cut out.
std::vector<std::size_t> scan_order(std::size_t n, const Kidnapping& kidnapping) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < n; ++k) {
    if (kidnapping.skip == 0 || k < kidnapping.at || k >= kidnapping.at + kidnapping.skip) order.push_back(k);
  }
  return order;
}

/// One line of the --log CSV.
void log_line(std::ostream& out, Timestamp stamp, const LocalizationResult& r, std::size_t points, double ms,
              double point_match) {
  out << stamp << ',' << to_string(r.status) << ',' << r.pose.x << ',' << r.pose.y << ',' << r.pose.yaw << ','
      << std::sqrt(r.covariance(0, 0) + r.covariance(1, 1)) << ',' << std::sqrt(r.covariance(2, 2)) << ','
      << r.match_fraction << ',' << r.scan_cells << ',' << points << ',' << ms << ',' << point_match << ",\""
      << r.message << "\"\n";
}

/// The traversal's own positions at the stamps in the map's world frame: a RobotCar traversal's INS
/// (its odometry, placed by the map's georeference), a KITTI or PCD source's poses, else the
/// odometry given; *what says which.
std::vector<Eigen::Vector2d> traversal_positions(const Job& job, const std::vector<Timestamp>& stamps, std::string* what) {
  const bool poses = job.source->has_poses();
  const SensorTrajectory trajectory = poses ? job.source->ground_truth({}).trajectory : job.odometry;
  *what = poses ? "the source's poses" : job.odometry_used;
  std::vector<Eigen::Vector2d> out;
  out.reserve(stamps.size());
  for (Timestamp t : stamps) {
    if (trajectory.covers(t)) out.push_back(trajectory.T_world_sensor(t).translation().head<2>());
  }
  return out;
}

std::string percent_text(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * fraction);
  return buf;
}

/// Why the localisation did not work, or "" (see LocalizeSummary::failure); `localised`: the filter ran.
std::string localisation_failure(const LocalizeSummary& s, bool localised) {
  std::string why;
  auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
  const LocalizeQualityConfig& q = s.quality;
  if (s.on_map_share < q.min_on_map_share) {
    char margin[32];
    std::snprintf(margin, sizeof margin, "%g m", q.on_map_margin);
    add("the traversal is not on this map: " + percent_text(s.on_map_share) + " of its " + std::to_string(s.on_map_positions) +
        " positions (" + s.on_map_position_source + ") lie within " + margin + " of the map's submaps (quality.min_on_map_share " +
        percent_text(q.min_on_map_share) + ")");
  }
  if (localised && s.tracking == 0) add("it never converged (no scan reached tracking)");
  else if (localised && s.final_status == to_string(LocalizationStatus::kLost)) add("it ended lost");
  if (localised && s.match_fraction_scans > 0 && s.match_fraction_median < q.min_match_fraction) {
    add("the traversal does not match the map at the estimates: a median " + percent_text(s.match_fraction_median) +
        " of the scan points match it after convergence (quality.min_match_fraction " + percent_text(q.min_match_fraction) +
        "): a traversal of another world, or estimates off the map's surfaces");
  }
  char distance[96];
  std::snprintf(distance, sizeof distance, "the start is %.1f m from the nearest map cell", s.start_distance_to_map);
  if (s.start_distance_to_map > kOutsideMapDistance) add(std::string(distance) + ", outside the map");
  else if (!why.empty()) add(distance);
  return why;
}

}  // namespace

OnMapCount count_on_map(const std::vector<SubmapInfo>& index, const std::vector<Eigen::Vector2d>& positions_world,
                        double margin) {
  OnMapCount c;
  for (const Eigen::Vector2d& p : positions_world) {
    ++c.positions;
    for (const SubmapInfo& s : index) {
      if (s.cell_count == 0) continue;
      const double dx = std::max({s.bounds_min.x() - p.x(), 0.0, p.x() - s.bounds_max.x()});
      const double dy = std::max({s.bounds_min.y() - p.y(), 0.0, p.y() - s.bounds_max.y()});
      if (std::hypot(dx, dy) <= margin) {  // NaN positions compare false: not on the map
        ++c.on_map;
        break;
      }
    }
  }
  return c;
}

double median_of(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

LocalizeInit parse_localize_init(const std::string& name) {
  if (name == "uniform") return LocalizeInit::kUniform;
  if (name == "gaussian") return LocalizeInit::kGaussian;
  throw InputError("--init: expected uniform or gaussian, found " + quote_input(name));
}

const char* to_string(LocalizeInit init) { return init == LocalizeInit::kGaussian ? "gaussian" : "uniform"; }

LocalizeSummary run_localize(const LocalizeOptions& o, const LocalizeProgressFn& progress, const Kidnapping& kidnapping) {
  const auto start = Clock::now();
  Job job(o);
  LocalizeSummary summary;
  const std::vector<Timestamp> stamps = usable_stamps(*job.source, job.odometry, o.start_scan, o.max_scans,
                                                     &summary.scans_without_odometry);
  const LocalizeQualityConfig& quality = job.config.quality;
  summary.quality = quality;
  const Eigen::Isometry3d T0 = start_pose(o, job, stamps.front(), &summary);
  job.open_map_view();
  const OnMapCount on_map = count_on_map(job.map->index(), traversal_positions(job, stamps, &summary.on_map_position_source),
                                         quality.on_map_margin);
  summary.on_map_positions = on_map.positions;
  summary.on_map_share = on_map.share();
  if (o.strict && summary.on_map_share < quality.min_on_map_share) {  // not this map's traversal: nothing to localise
    summary.final_status = to_string(LocalizationStatus::kUninitialized);
    summary.failure = localisation_failure(summary, false);
    summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return summary;
  }
  PointSelector selector(o.method, job.config.scans, method_labels(o, job.source, stamps, job.config.scans));
  SweepCompensator compensator(job.config.scans, job.source->motion_compensated());
  NdtMcl mcl(job.config.mcl, job.map);
  initialise(o, T0, &mcl);
  const std::vector<std::size_t> order = scan_order(stamps.size(), kidnapping);
  std::vector<StampedPose> estimates;
  std::ostringstream log;
  log << "stamp_us,status,x,y,yaw,sd_xy,sd_yaw,match,scan_cells,points,filter_ms,point_match,message\n";
  LocalizationStatus previous = LocalizationStatus::kInitializing;
  const PointMatchParams match_params{quality.point_max_mahalanobis, quality.point_tolerance, quality.max_points};
  std::vector<double> converged_matches;  // the points' match per scan from the first tracking one on
  bool converged = false;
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
    const double point_match = match_points(*job.map, r.T_world_vehicle, points, match_params).fraction();
    converged = converged || r.status == LocalizationStatus::kTracking;
    if (converged) converged_matches.push_back(point_match);
    estimates.push_back({stamps[k], r.T_world_vehicle});
    count_status(r.status, &summary);
    summary.lost_episodes += r.status == LocalizationStatus::kLost && previous != LocalizationStatus::kLost;
    previous = r.status;
    if (!o.log.empty()) log_line(log, stamps[k], r, points.size(), ms, point_match);
    if (progress) {
      progress({i + 1, order.size(), std::chrono::duration<double>(Clock::now() - start).count(), to_string(r.status),
                r.match_fraction});
    }
  }
  join.finish();  // rethrows an error of the scan preparation
  summary.final_status = to_string(previous);
  const Trajectory estimate(std::move(estimates), o.output);
  summary.scans = order.size();
  summary.match_fraction_scans = converged_matches.size();
  summary.match_fraction_median = median_of(std::move(converged_matches));
  evaluate(job.reference, estimate, &summary);  // before any output: a failed evaluation leaves nothing behind
  summary.failure = localisation_failure(summary, true);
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

std::string localize_summary_json(const LocalizeOptions& o, const LocalizeSummary& s) {
  using json = nlohmann::ordered_json;  // the keys in the documented order
  // JSON has no infinity (a map without cells is infinitely far): null, as for a measure not taken.
  auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j = {{"output", o.output},
            {"written", s.written},
            {"method", to_string(o.method)},
            {"init_pose_source", s.init_pose_source},
            {"scans", s.scans},
            {"scans_without_odometry", s.scans_without_odometry},
            {"points", s.points},
            {"points_kept", s.points_kept},
            {"odometry_gaps", s.odometry_gaps},
            {"tracking", s.tracking},
            {"initializing", s.initializing},
            {"lost", s.lost},
            {"lost_episodes", s.lost_episodes},
            {"final_status", s.final_status},
            {"seconds", s.seconds},
            {"filter_seconds", s.filter_seconds},
            {"prepare_seconds", s.prepare_seconds},
            {"start_distance_to_map", number(s.start_distance_to_map)},
            {"on_map_share", s.on_map_positions ? json(s.on_map_share) : json(nullptr)},
            {"on_map_positions", s.on_map_positions},
            {"on_map_position_source", s.on_map_position_source},
            {"on_map_margin", s.quality.on_map_margin},
            {"min_on_map_share", s.quality.min_on_map_share},
            {"match_fraction_median", s.match_fraction_scans ? json(s.match_fraction_median) : json(nullptr)},
            {"match_fraction_scans", s.match_fraction_scans},
            {"min_match_fraction", s.quality.min_match_fraction},
            {"failure", s.failure}};
  if (s.has_evaluation) {
    j["evaluation"] = {{"ate_rmse", number(s.ate_rmse)},
                       {"ate_rmse_converged", number(s.ate_rmse_converged)},
                       {"ate_rmse_last_quarter", number(s.ate_rmse_last_quarter)},
                       {"converged", s.converged},
                       {"convergence_time", number(s.convergence_time)},
                       {"associated", s.associated}};
  } else {
    j["evaluation"] = nullptr;
  }
  return j.dump(2) + "\n";
}

}  // namespace steadymap
