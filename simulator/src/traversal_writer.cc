// Writing one traversal folder: navigation files, extrinsics, the scans (in parallel), truth.
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/simulator/labels.h"
#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/simulate.h"
#include "steadymap/simulator/writers.h"
#include "truth_text.h"

namespace steadymap::sim {
namespace fs = std::filesystem;
namespace {

void write_extrinsics(const std::string& dir) {
  for (const Extrinsic& e : robotcar_extrinsics()) {
    char line[256];
    const auto& v = e.xyzrpy;
    std::snprintf(line, sizeof line, "%g %g %g %g %g %g\n", v[0], v[1], v[2], v[3], v[4], v[5]);
    write_file(dir + "/" + e.name + ".txt", std::string(line));
  }
}

std::string stamp_name(Timestamp t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%" PRId64, static_cast<std::int64_t>(t));
  return buf;
}

// All files of scan k; returns its point count.
std::size_t write_scan(const Traversal& trav, const SimulationConfig& config, const std::string& dir, std::size_t k,
                       CastScratch& scratch) {
  const SimScan scan = trav.generate_scan(k, scratch);
  const std::vector<std::size_t> order = bin_order(scan);
  const std::string stamp = stamp_name(scan.timing.stamp_us);
  write_velodyne_bin(dir + "/velodyne_left/" + stamp + ".bin", scan, order);
  if (config.raw_png) write_velodyne_png(dir + "/velodyne_left/" + stamp + ".png", scan);
  write_labels(dir + "/velodyne_left_labels/" + stamp + ".label",
               network_labels(scan, order, config.labels, stream_seed(trav.scan_stream(k), 99)));
  write_truth(dir + "/truth/velodyne_left/" + stamp + ".truth", scan, order);
  return order.size();
}

// Casts and writes every scan with config.threads workers; the calling thread reports progress.
std::vector<std::size_t> write_scans(const Traversal& trav, const SimulationConfig& config, const std::string& dir,
                                     const ProgressFn& progress) {
  const std::size_t n = trav.scans().size();
  std::vector<std::size_t> points(n, 0);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    CastScratch scratch;
    for (std::size_t k; !failed && (k = next++) < n;) {
      try {
        points[k] = write_scan(trav, config, dir, k, scratch);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      ++done;
    }
  };
  const unsigned threads = config.threads > 0 ? static_cast<unsigned>(config.threads) : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);
  while (done < n && !failed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (progress && done < n && !failed) progress({done, n, trav.spec().name});
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress({n, n, trav.spec().name});
  return points;
}

void write_truth_files(const Traversal& trav, const SimulationConfig& config, const std::string& dir,
                       const WorldFrame& world, const std::vector<std::size_t>& points) {
  const Eigen::Isometry3d T_world_local = world.T_utm_world().inverse() * trav.town().T_utm_local;
  const Eigen::Isometry3d T_stereo_velo = T_stereo("velodyne_left");
  std::vector<StampedPose> poses;
  std::string stamps;
  for (const ScanTiming& s : trav.scans()) {
    poses.push_back({s.stamp_us, T_world_local * trav.T_local_stereo_at(s.stamp_us) * T_stereo_velo});
    stamps += stamp_name(s.stamp_us) + " 1\n";
  }
  write_file(dir + "/velodyne_left.timestamps", stamps);
  write_tum(dir + "/truth/poses_velodyne.tum", Trajectory(poses, dir + "/truth/poses_velodyne.tum"));
  write_file(dir + "/truth/README", detail::truth_readme());
  write_file(dir + "/truth/world_frame.json", world.to_json() + "\n");
  write_file(dir + "/truth/traversal.json", detail::traversal_json(trav, config, points) + "\n");
}

std::uintmax_t folder_bytes(const std::string& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) bytes += e.file_size();
  }
  return bytes;
}

}  // namespace

TraversalSummary write_traversal(const Traversal& trav, const SimulationConfig& config, const std::string& dir,
                                 WorldFrame* world, bool define_world, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::string staging = dir + ".partial";
  std::error_code ec;
  fs::remove_all(staging, ec);
  const NavFiles nav = make_nav_files(trav, config.nav, stream_seed(config.seed, kNavStream, static_cast<std::uint64_t>(trav.spec().index)));
  if (define_world) {
    world->origin = nav.first_ins;
    world->reference_traversal = trav.spec().name;
  }
  std::vector<std::size_t> points;
  try {
    for (const char* sub : {"velodyne_left", "velodyne_left_labels", "gps", "gt", "extrinsics", "truth/velodyne_left"}) {
      fs::create_directories(staging + "/" + sub, ec);
      if (ec) throw InputError(located(staging + "/" + sub, "", "cannot create folder: " + ec.message()));
    }
    write_file(staging + "/gps/ins.csv", nav.ins_csv);
    write_file(staging + "/gps/gps.csv", nav.gps_csv);
    write_file(staging + "/gt/radar_odometry.csv", nav.radar_odometry_csv);
    write_file(staging + "/radar.timestamps", nav.radar_timestamps);
    write_extrinsics(staging + "/extrinsics");
    points = write_scans(trav, config, staging, progress);
    write_truth_files(trav, config, staging, *world, points);
  } catch (...) {
    // A write error (disk full, ...) leaves no half traversal behind; a killed run leaves the
    // .partial folder, which the next run removes.
    fs::remove_all(staging, ec);
    throw;
  }
  fs::remove_all(dir, ec);
  fs::rename(staging, dir, ec);
  if (ec) throw InputError(located(dir, "", "cannot rename the finished traversal into place: " + ec.message()));
  TraversalSummary s;
  s.name = trav.spec().name;
  s.day = trav.spec().day;
  s.mapping = trav.spec().mapping;
  s.scans = points.size();
  for (std::size_t p : points) s.points += p;
  s.length_m = trav.distance_driven();
  s.bytes = folder_bytes(dir);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace steadymap::sim
