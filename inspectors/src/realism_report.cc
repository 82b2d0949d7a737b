#include "steadymap/inspectors/realism_report.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One scan to process: set s, its scan k, stored at sets[s].scans[slot].
struct WorkItem {
  std::size_t set = 0, scan = 0, slot = 0;
};

std::vector<std::size_t> chosen_scans(std::size_t count, std::size_t every, std::size_t max_scans) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count && (max_scans == 0 || out.size() < max_scans); k += every) out.push_back(k);
  return out;
}

/// Runs every item on `threads` threads; each result lands in its own slot, so the outcome does not
/// depend on which thread ran what. The first error is rethrown after all threads stopped.
void run_items(std::vector<DataSetRealism>* sets, const std::vector<WorkItem>& items, int threads, const RealismConfig& c,
               const RealismProgressFn& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    std::vector<Eigen::Vector3f> points;
    std::vector<RealismClass> classes;
    std::vector<std::uint32_t> ids;
    for (std::size_t i; !failed && (i = next++) < items.size();) {
      const WorkItem& w = items[i];
      DataSetRealism& set = (*sets)[w.set];
      try {
        read_realism_scan(set.input, w.scan, &points, &classes, &ids);
        set.scans[w.slot] = scan_realism(points, classes, c, ids);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      ++done;
    }
  };
  const unsigned n = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n; ++t) pool.emplace_back(worker);
  while (done < items.size() && !failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (progress && done < items.size() && !failed) progress(done, items.size());
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(items.size(), items.size());
}

void add_counts(const std::vector<double>& from, std::vector<double>* to) {
  if (to->empty()) to->assign(from.size(), 0.0);
  for (std::size_t i = 0; i < from.size(); ++i) (*to)[i] += from[i];
}

KeptSummary kept_summary(const std::vector<double>& kept) {
  KeptSummary k;
  k.scans = static_cast<std::size_t>(std::count_if(kept.begin(), kept.end(), [](double v) { return std::isfinite(v); }));
  k.median = percentile_of_finite(kept, 50);
  k.p10 = percentile_of_finite(kept, 10);
  k.p90 = percentile_of_finite(kept, 90);
  return k;
}

void add_by_id(const std::vector<std::pair<std::uint32_t, double>>& from, std::map<std::uint32_t, double>* to) {
  for (const auto& [id, v] : from) (*to)[id] += v;
}

/// The per-set summaries, scans in order.
void summarise(DataSetRealism* d, const RealismConfig& c) {
  std::map<std::uint32_t, double> by_id, by_id_low;
  std::vector<double> points, kept, along, semi, kept_beside, kept_open;
  for (const ScanRealism& s : d->scans) {
    add_counts(s.range_counts, &d->pooled.range);
    add_counts(s.linearity_counts, &d->pooled.linearity);
    add_counts(s.planarity_counts, &d->pooled.planarity);
    add_counts(s.scattering_counts, &d->pooled.scattering);
    points.push_back(static_cast<double>(s.points));
    kept.push_back(s.kept_share());
    if (s.has_ids) (s.building_beside ? kept_beside : kept_open).push_back(s.kept_share());
    add_by_id(s.info_xx_by_id, &by_id);
    if (s.has_ids && s.kept_share() < c.low_kept_share) {  // NaN compares false: not a low scan
      add_by_id(s.info_xx_by_id, &by_id_low);
      ++d->low_scans;
    }
    along.push_back(s.along_across());
    semi.push_back(s.semi_static_share());
  }
  d->median_points = percentile_of_finite(points, 50);
  d->kept = kept_summary(kept);
  d->kept_building_beside = kept_summary(kept_beside);
  d->kept_no_building = kept_summary(kept_open);
  d->kept_by_semi_static = kept_by_semi_static_bin(d->scans, c.semi_static_edges);
  d->along_by_id.assign(by_id.begin(), by_id.end());
  d->along_by_id_low.assign(by_id_low.begin(), by_id_low.end());
  d->along_across_median = percentile_of_finite(along, 50);
  d->semi_static_median = percentile_of_finite(semi, 50);
}

/// JS divergence, NaN when either side has no counts (a set without cells in range).
double js_or_nan(const std::vector<double>& p, const std::vector<double>& q) {
  double sp = 0, sq = 0;
  for (double v : p) sp += v;
  for (double v : q) sq += v;
  return sp > 0 && sq > 0 ? js_divergence_bits(p, q) : kNaN;
}

bool has_ground_truth(const std::string& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(dir) / "gt" / "radar_odometry.csv", ec);
}

/// The folders whose ground truth the report takes, real then simulated, each once.
std::vector<std::pair<std::string, std::string>> ground_truth_dirs(const RealismOptions& o) {
  std::vector<std::pair<std::string, std::string>> out;
  auto add = [&](const std::string& dir, const char* role) {
    for (const auto& [d, r] : out) {
      if (d == dir) return;
    }
    out.emplace_back(dir, role);
  };
  for (const std::string& d : o.gt_real_dirs) add(d, "real");
  for (const std::string& d : o.real_dirs) if (has_ground_truth(d)) add(d, "real");
  for (const std::string& d : o.gt_sim_dirs) add(d, "sim");
  // A --sim folder joins the ground-truth section when it is a simulated traversal (it has the truth
  // to measure the drift against); a real one standing in for simulated scans does not.
  for (const std::string& d : o.sim_dirs) {
    if (has_ground_truth(d) && std::filesystem::exists(std::filesystem::path(d) / "truth" / "poses_velodyne.tum")) add(d, "sim");
  }
  return out;
}

}  // namespace

std::vector<KeptSummary> kept_by_semi_static_bin(const std::vector<ScanRealism>& scans, const std::vector<double>& edges) {
  std::vector<std::vector<double>> kept(edges.size() + 1);
  for (const ScanRealism& s : scans) {
    const int bin = semi_static_bin(s.semi_static_share(), edges);
    if (bin >= 0) kept[static_cast<std::size_t>(bin)].push_back(s.kept_share());
  }
  std::vector<KeptSummary> out;
  for (const std::vector<double>& k : kept) out.push_back(kept_summary(k));
  return out;
}

GroundTruthSet open_ground_truth(const std::string& dir, const std::string& role, const GroundTruthRealismConfig& config) {
  GroundTruthSet g;
  g.dir = dir;
  g.name = std::filesystem::path(dir).lexically_normal().filename().string();
  if (g.name.empty()) g.name = std::filesystem::path(dir).lexically_normal().parent_path().filename().string();
  g.role = role;
  const std::string csv = (std::filesystem::path(dir) / "gt" / "radar_odometry.csv").string();
  if (!has_ground_truth(dir)) throw InputError(located(csv, "", "expected a ground truth file (gt/radar_odometry.csv) in " + dir));
  const Trajectory truth = role == "sim" ? read_truth_radar_poses(dir) : Trajectory();
  if (role == "sim" && truth.empty()) throw InputError(located(dir, "", "expected a simulated traversal with truth/poses_velodyne.tum"));
  g.stats = ground_truth_realism(read_radar_odometry_csv(csv), truth, config);
  return g;
}

std::string RealismOptions::validate() const {
  if (real_dirs.empty() && sim_dirs.empty() && gt_real_dirs.empty() && gt_sim_dirs.empty()) {
    return "expected at least one --real, --sim, --real-gt or --sim-gt folder";
  }
  if (std::string e = gt_config.validate(); !e.empty()) return "gt_config." + e;
  if (sim_every < 1) return "sim_every: expected ≥ 1";
  if (real_every < 1) return "real_every: expected ≥ 1";
  if (threads < 0) return "threads: expected ≥ 0";
  if (std::string e = config.validate(); !e.empty()) return "config." + e;
  return "";
}

double percentile_of_finite(std::vector<double> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

RealismReport realism_report(const RealismOptions& o, const RealismProgressFn& progress) {
  if (std::string e = o.validate(); !e.empty()) throw InputError("realism: " + e);
  RealismReport report;
  report.config = o.config;
  report.gt_config = o.gt_config;
  for (const auto& [dirs, role, every] : {std::tuple{&o.real_dirs, "real", o.real_every}, std::tuple{&o.sim_dirs, "sim", o.sim_every}}) {
    for (const std::string& dir : *dirs) {
      DataSetRealism d;
      d.input = open_realism_data_set(dir);
      d.role = role;
      d.scan_indices = chosen_scans(d.input.scan_paths.size(), every, o.max_scans);
      d.scans.resize(d.scan_indices.size());
      report.sets.push_back(std::move(d));
    }
  }
  for (const auto& [dir, role] : ground_truth_dirs(o)) report.ground_truths.push_back(open_ground_truth(dir, role, o.gt_config));
  std::vector<WorkItem> items;
  for (std::size_t s = 0; s < report.sets.size(); ++s) {
    for (std::size_t j = 0; j < report.sets[s].scan_indices.size(); ++j) items.push_back({s, report.sets[s].scan_indices[j], j});
  }
  run_items(&report.sets, items, o.threads, o.config, progress);
  for (DataSetRealism& d : report.sets) summarise(&d, o.config);
  for (std::size_t s = 0; s < report.sets.size(); ++s) {
    if (report.sets[s].role != "sim") continue;
    for (std::size_t r = 0; r < report.sets.size(); ++r) {
      if (report.sets[r].role != "real") continue;
      const RealismHistograms& a = report.sets[s].pooled;
      const RealismHistograms& b = report.sets[r].pooled;
      report.pairs.push_back({s, r, js_or_nan(a.range, b.range), js_or_nan(a.linearity, b.linearity),
                              js_or_nan(a.planarity, b.planarity), js_or_nan(a.scattering, b.scattering)});
    }
  }
  return report;
}

}  // namespace steadymap
