// Localisation benchmark: NDT-MCL (steadymap::localizer) update time per scan and real-time factor
// for 250 / 500 / 1000 particles, and in the same run pcl::NormalDistributionsTransform aligning
// each scan to the same map's points (the archive's cell means) with the odometry as the initial
// guess: its time per scan and its ATE on the same drive.
//
// Input: the toy world of tests/localizer/toy_world.h (a 191 m loop through a small town, scans
// simulated with RobotCar-like density), unless --map/--scans say otherwise in a later version.
//   bench_localization [--particles 250,500,1000] [--threads 2] [--azimuths 1800] [--scans N]
//                      [--rate 20] [--max-cells 150] [--pcl 0|1] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "bench_localization_pcl.h"
#include "steadymap/formats/archive.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "toy_world.h"

namespace {

using steadymap::Pose2;

struct Options {
  std::vector<std::size_t> particles{250, 500, 1000};
  std::size_t threads = 2;
  int azimuths = 1800;     ///< Beams per ring: 1800 gives ~20k points per scan, like RobotCar's .bin.
  std::size_t scans = 0;   ///< 0: the whole drive.
  double rate_hz = 20.0;   ///< Scan rate for the real-time factor (Velodyne HDL-32E: 20 Hz).
  std::string json;
  bool pcl = true;         ///< --pcl 0 skips the PCL comparison.
  std::size_t max_cells = 150;  ///< NdtMclConfig::measurement.max_scan_cells.
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--particles") {
      o.particles.clear();
      std::stringstream ss(value);
      for (std::string item; std::getline(ss, item, ',');) o.particles.push_back(std::stoul(item));
    } else if (key == "--threads") o.threads = std::stoul(value);
    else if (key == "--azimuths") o.azimuths = std::stoi(value);
    else if (key == "--scans") o.scans = std::stoul(value);
    else if (key == "--rate") o.rate_hz = std::stod(value);
    else if (key == "--json") o.json = value;
    else if (key == "--pcl") o.pcl = value != "0";
    else if (key == "--max-cells") o.max_cells = std::stoul(value);
    else {
      std::fprintf(stderr, "bench_localization: unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return o;
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  std::vector<double> wall_ms, cpu_ms;
  double mean(const std::vector<double>& v) const { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
  double percentile(std::vector<double> v, double p) const {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * (v.size() - 1))];
  }
};

struct Row {
  std::string method;
  Timing timing;
  double ate = 0.0;
  std::size_t scans = 0, lost = 0;
};

double ate_rmse(const std::vector<Pose2>& est, const std::vector<Eigen::Isometry3d>& truth, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < est.size(); ++i) {
    const Pose2 t = steadymap::to_pose2(truth[i]);
    sum += (est[i].x - t.x) * (est[i].x - t.x) + (est[i].y - t.y) * (est[i].y - t.y);
  }
  return std::sqrt(sum / static_cast<double>(est.size() - from));
}

Row run_mcl(const std::string& archive, const std::vector<Eigen::Isometry3d>& drive,
            const std::vector<Eigen::Isometry3d>& odometry, const std::vector<std::vector<Eigen::Vector3f>>& scans,
            std::size_t particles, const Options& o) {
  steadymap::NdtMclConfig config;
  config.measurement.max_scan_cells = o.max_cells;
  const std::size_t threads = o.threads;
  config.num_particles = particles;
  config.num_threads = threads;
  steadymap::NdtMcl mcl(config, archive);
  mcl.initialize_gaussian(drive[0], steadymap::GaussianInit{0.3, 0.03});
  Row row;
  row.method = "ndt-mcl " + std::to_string(particles) + " particles, " + std::to_string(threads) + " threads, " +
               std::to_string(o.max_cells) + " cells";
  std::vector<Pose2> est;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    if (k > 0) mcl.predict(odometry[k - 1]);
    const steadymap::LocalizationResult r = mcl.update(scans[k]);
    row.timing.cpu_ms.push_back(thread_cpu_ms() - c0);
    row.timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    est.push_back(r.pose);
    row.lost += r.status == steadymap::LocalizationStatus::kLost;
  }
  row.scans = scans.size();
  row.ate = ate_rmse(est, drive, 0);
  return row;
}

Row run_pcl(const std::string& archive, const std::vector<Eigen::Isometry3d>& drive,
            const std::vector<Eigen::Isometry3d>& odometry, const std::vector<std::vector<Eigen::Vector3f>>& scans) {
  // Target: the mean of every occupied cell with a Gaussian (what the archive holds).
  const steadymap::ArchiveReader reader(archive);
  std::vector<Eigen::Vector3f> target;
  for (const steadymap::SubmapInfo& info : reader.index()) {
    const steadymap::Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      if (s.cells[i].log_odds > 0.0f && s.cells[i].n >= reader.metadata().gaussian.min_points) {
        target.push_back(s.cells[i].mean_world(s.keys[i], reader.metadata().voxel_size).cast<float>());
      }
    }
  }
  steadymap::bench::PclNdt ndt(target, steadymap::bench::PclNdtSettings{});
  Row row;
  row.method = "pcl::NormalDistributionsTransform (1 thread)";
  std::vector<Pose2> est;
  Eigen::Isometry3d T = drive[0];
  for (std::size_t k = 0; k < scans.size(); ++k) {
    if (k > 0) T = T * odometry[k - 1];  // odometry as the initial guess
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    T = ndt.align(scans[k], T);
    row.timing.cpu_ms.push_back(thread_cpu_ms() - c0);
    row.timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    est.push_back(steadymap::to_pose2(T));
  }
  row.scans = scans.size();
  row.ate = ate_rmse(est, drive, 0);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "steadymap_bench_localization";
  fs::create_directories(dir);
  const std::string archive = (dir / "toy.h5").string();
  const steadymap::test::ToyWorld world = steadymap::test::make_toy_world();
  steadymap::test::write_toy_archive(world, archive);
  std::vector<Eigen::Isometry3d> drive = steadymap::test::toy_drive(world);
  if (o.scans > 0 && o.scans < drive.size()) drive.resize(o.scans);
  const auto odometry = steadymap::test::drifting_odometry(drive);
  std::vector<std::vector<Eigen::Vector3f>> scans;
  std::size_t points = 0;
  for (std::size_t k = 0; k < drive.size(); ++k) {
    scans.push_back(steadymap::test::simulate_scan(world, drive[k], 100 + k, o.azimuths));
    points += scans.back().size();
  }
  std::printf("toy world: %zu scans, %.0f points per scan on average, scan period %.1f ms\n", scans.size(),
              static_cast<double>(points) / scans.size(), 1e3 / o.rate_hz);

  std::vector<Row> rows;
  for (std::size_t n : o.particles) rows.push_back(run_mcl(archive, drive, odometry, scans, n, o));
  if (o.pcl) rows.push_back(run_pcl(archive, drive, odometry, scans));

  const double period_ms = 1e3 / o.rate_hz;
  std::printf("%-56s %9s %9s %9s %9s %8s %8s\n", "method", "mean ms", "p95 ms", "cpu ms", "RT factor", "ATE m", "lost");
  std::ostringstream json;
  json << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double mean = r.timing.mean(r.timing.wall_ms), p95 = r.timing.percentile(r.timing.wall_ms, 0.95);
    const double cpu = r.timing.mean(r.timing.cpu_ms);
    std::printf("%-56s %9.3f %9.3f %9.3f %9.1f %8.3f %8zu\n", r.method.c_str(), mean, p95, cpu, period_ms / mean, r.ate,
                r.lost);
    json << "  {\"method\": \"" << r.method << "\", \"mean_ms\": " << mean << ", \"p95_ms\": " << p95
         << ", \"cpu_ms\": " << cpu << ", \"real_time_factor\": " << period_ms / mean << ", \"ate_rmse_m\": " << r.ate
         << ", \"scans\": " << r.scans << "}" << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "]\n";
  if (!o.json.empty()) std::ofstream(o.json) << json.str();
  return 0;
}
