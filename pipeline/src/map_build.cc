// build_map: plan → (producer thread: read, partition, deskew) → MapBuilder → finished submaps
// streamed to the archive writer; checkpoints every N scans.
#include "steadymap/pipeline/map_build.h"

#include <signal.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "build_metadata.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/scan_preparer.h"
#include "scan_queue.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/exclusive_lock.h"
#include "steadymap/ndt_om/map_builder.h"
#include "steadymap/pipeline/checkpoint.h"

namespace steadymap {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

/// Removes "<output>.tmp-<pid>-<n>" files left by a killed build whose process is gone.
void remove_stale_temporaries(const std::string& output) {
  const fs::path out(output);
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string prefix = out.filename().string() + ".tmp-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

/// Removes a finished build's checkpoint: only the files a checkpoint consists of (and their
/// temporaries), then the folder if that left it empty, so a --checkpoint-dir naming some other
/// folder loses nothing else.
void remove_checkpoint(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool ours = name.rfind("state.bin", 0) == 0 || (name.rfind("submap_", 0) == 0 && name.find(".bin") != std::string::npos);
    if (ours && e.is_regular_file(ec)) fs::remove(e.path(), ec);
  }
  fs::remove(dir, ec);  // fails, harmlessly, when other files remain
}

void check_options(const BuildOptions& o) {
  if (o.output.empty()) throw InputError("build: expected an output archive (-o MAP.h5)");
  if (std::string e = o.config.validate(); !e.empty()) throw InputError("build config: " + e);
  if (o.map_classes.empty()) throw InputError("build: the map classes must not be empty");
  if (o.map_classes != ClassSet::all() && !o.config.partition.semantic_filter && !o.config.partition.dynamic_filter) {
    throw InputError("build: map classes " + o.map_classes.to_string() +
                     " need the semantic or the dynamic filter (partition.semantic_filter / partition.dynamic_filter)");
  }
}

/// The mutable state of one build run.
struct Run {
  Run(const BuildOptions& o, std::string checkpoint_dir) : options(o), dir(std::move(checkpoint_dir)) {}
  const BuildOptions& options;
  std::string dir;  // checkpoint folder
  std::unique_ptr<ArchiveWriter> writer;
  std::unique_ptr<MapBuilder> builder;
  std::vector<TileKey> streamed;
  std::uint64_t scans_used = 0;
  std::size_t cells_written = 0;

  void stream(Submap s) {
    if (s.keys.empty()) return;
    cells_written += s.keys.size();
    if (options.checkpoint_every) save_submap_file(dir + "/submap_" + std::to_string(streamed.size()) + ".bin", s);
    streamed.push_back(s.key);
    writer->add_submap(std::move(s));
  }
  void checkpoint(const std::string& print, const build::PreparedScan& ps) {
    CheckpointState s;
    s.fingerprint = print;
    BuilderSnapshot b = builder->snapshot();
    s.next_scan = b.scans_inserted;
    s.counters = b.counters;
    s.submaps = std::move(b.submaps);
    s.tracks = ps.snapshot.tracks;
    s.next_track_id = ps.snapshot.next_id;
    s.tracker_last_stamp = ps.snapshot.last_stamp;
    s.tracker_motion_labels_seen = ps.snapshot.motion_labels_seen;
    s.streamed = streamed;
    s.scans_used = scans_used;
    s.tracker_traversal = ps.snapshot.traversal;
    save_checkpoint_state(dir + "/state.bin", s);
  }
  /// Loads a checkpoint: re-streams its submaps and restores the builder; returns the next scan.
  std::uint64_t resume(const std::string& print, build::ScanPreparer* preparer, const build::Plan& plan) {
    const CheckpointState s = load_checkpoint_state(dir + "/state.bin");
    if (s.fingerprint != print) {
      throw InputError(located(dir + "/state.bin", "", "the checkpoint belongs to a build with other traversals or options; "
                                                       "rerun without --resume to start over"));
    }
    for (std::size_t i = 0; i < s.streamed.size(); ++i) {
      Submap sub = load_submap_file(dir + "/submap_" + std::to_string(i) + ".bin");
      if (sub.key != s.streamed[i]) throw InputError(located(dir + "/submap_" + std::to_string(i) + ".bin", "", "holds another submap than the checkpoint lists"));
      streamed.push_back(sub.key);
      cells_written += sub.keys.size();
      writer->add_submap(std::move(sub));
    }
    builder->restore({s.submaps, s.counters, s.next_scan});
    scans_used = s.scans_used;
    const std::size_t tracker_traversal = s.tracker_traversal;
    if (s.next_scan < plan.total_scans && plan.locate(s.next_scan).first == tracker_traversal) {
      preparer->restore({tracker_traversal, s.tracks, s.next_track_id, s.tracker_last_stamp, s.tracker_motion_labels_seen});
    }
    return s.next_scan;
  }
};

/// The sensor origin of every scan of the plan, in build order [m, world].
std::vector<Eigen::Vector3d> scan_origins(const build::Plan& plan, const MapperConfig& config) {
  std::vector<Eigen::Vector3d> origins;
  for (const build::TraversalPlan& t : plan.traversals) {
    for (Timestamp s : t.stamps) origins.push_back(t.pose(t.sweep_stamp(s, config.scan_period)).translation());
  }
  return origins;
}

BuildProgress progress_of(const Run& run, std::uint64_t done, std::uint64_t total, std::uint64_t first, Clock::time_point start) {
  BuildProgress p;
  p.scans_done = done;
  p.scans_total = total;
  p.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  p.scans_per_second = (done - first) / std::max(1e-9, p.seconds);
  p.eta_seconds = (total - done) / std::max(1e-9, p.scans_per_second);
  p.cells_in_memory = run.builder->cells_in_memory();
  p.submaps_written = run.streamed.size();
  return p;
}

BuildSummary summarize(const Run& run, const build::Plan& plan, std::uint64_t first, Clock::time_point start,
                       Clock::time_point run_start) {
  BuildSummary summary;
  const BuilderCounters& c = run.builder->counters();
  summary.output = run.options.output;
  summary.scans = run.scans_used;
  for (const build::TraversalPlan& t : plan.traversals) {
    summary.scans_without_pose += t.without_pose;
    summary.poses_used += t.name + ": " + t.poses_used + "\n";
  }
  summary.points = c.points;
  summary.points_fused = c.points_fused;
  summary.submaps = run.streamed.size();
  summary.cells = run.cells_written;
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.scans_per_second =
      (plan.total_scans - first) / std::max(1e-9, std::chrono::duration<double>(Clock::now() - run_start).count());
  summary.peak_rss_mb = peak_rss_mb();
  return summary;
}

}  // namespace

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

BuildSummary build_map(const BuildOptions& options, const ProgressFn& progress) {
  check_options(options);
  const ExclusiveLock output_lock(options.output, "output");  // one writer per output (and its checkpoint)
  const auto start = Clock::now();
  const build::Plan plan = build::make_plan(options);
  const MapperConfig& config = options.config;
  const LabelTable table = config.label_table.empty() ? LabelTable::semantickitti() : LabelTable::load(config.label_table);
  NdtOmConfig mc = config.map;
  mc.map_classes = options.map_classes;

  Run run{options, options.checkpoint_dir.empty() ? options.output + ".checkpoint" : options.checkpoint_dir};
  std::optional<ExclusiveLock> checkpoint_lock;  // a --checkpoint-dir may be shared by two outputs
  if (options.checkpoint_every || options.resume) checkpoint_lock.emplace(run.dir, "checkpoint");
  const std::string print = build::fingerprint(options);
  run.builder = std::make_unique<MapBuilder>(mc, build::make_metadata(options, plan, mc, table));
  run.writer = std::make_unique<ArchiveWriter>(options.output, run.builder->metadata());
  run.builder->stream_finished_submaps(scan_origins(plan, config), [&run](Submap s) { run.stream(std::move(s)); });
  build::ScanPreparer preparer(plan, config, table);
  std::uint64_t first = 0;
  // --resume without a checkpoint (killed before the first one) starts from the first scan, so a
  // scheduler can always pass --resume.
  const bool from_checkpoint = options.resume && fs::exists(run.dir + "/state.bin");
  if (from_checkpoint) first = run.resume(print, &preparer, plan);
  remove_stale_temporaries(options.output);  // of killed builds of this output (their process is gone)
  if (options.checkpoint_every) fs::create_directories(run.dir);

  // Producer thread: read, partition, deskew; this thread: the map.
  const std::uint64_t every = options.checkpoint_every;
  ScanQueue<build::PreparedScan> queue(3);
  std::thread producer([&] {
    queue.produce([&](std::uint64_t g, build::PreparedScan* ps) { preparer.prepare(g, every && (g + 1) % every == 0, ps); },
                  first, plan.total_scans);
  });
  JoinOnExit<build::PreparedScan> join(&queue, &producer);
  auto last_report = Clock::now();
  const auto run_start = Clock::now();
  build::PreparedScan ps;
  while (queue.pop(&ps)) {
    try {
      run.builder->insert(ps.scan);
    } catch (const InputError& e) {  // a point placed absurdly far: name the scan and where its pose came from
      const build::TraversalPlan& t = plan.traversals[ps.traversal];
      throw InputError(located(t.source->scan_path(ps.stamp_us), "scan " + std::to_string(ps.stamp_us),
                               std::string(e.what()) + " (placed with the pose from " + t.poses_used + ")"));
    }
    ++run.scans_used;
    if (ps.has_snapshot) run.checkpoint(print, ps);
    const bool last = ps.global_index + 1 == plan.total_scans;
    if (progress && (Clock::now() - last_report > std::chrono::seconds(1) || last)) {
      last_report = Clock::now();
      progress(progress_of(run, ps.global_index + 1, plan.total_scans, first, run_start));
    }
  }
  join.finish();  // rethrows a producer error
  run.builder->finish();  // the submaps still in memory, to the writer
  run.writer->commit();
  if (options.checkpoint_every || options.resume) remove_checkpoint(run.dir);
  BuildSummary summary = summarize(run, plan, first, start, run_start);
  summary.resumed = from_checkpoint;
  return summary;
}

}  // namespace steadymap
