// Localisation benchmark: NDT-MCL (steadymap::localizer) update time per scan and real-time factor
// for 250 / 500 / 1000 particles, and in the same run pcl::NormalDistributionsTransform aligning
// each scan to the same map's points (the archive's cell means) with the odometry as the initial
// guess: its time per scan and its ATE on the same drive.
//
// Two inputs:
//  - the toy world of tests/support/toy_world.h (a 191 m loop through a small town, scans
//    simulated with RobotCar-like density), the default:
//      bench_localization [--particles 250,500,1000] [--threads 2] [--azimuths 1800] [--scans N]
//                         [--rate 20] [--max-cells 150] [--pcl 0|1] [--json FILE]
//  - a real traversal localised in a real map (bench_localization_real.cc), with --map:
//      bench_localization --map MAP.h5 --traversal DIR --reference GT.tum [same options]
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_localization_common.h"
#include "bench_localization_pcl.h"
#include "bench_localization_real.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "toy_world.h"

namespace {

using steadymap::Pose2;
using steadymap::bench::Options;
using steadymap::bench::process_cpu_ms;
using steadymap::bench::Row;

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
            std::size_t particles, bool refine, const Options& o) {
  steadymap::NdtMclConfig config;
  config.refinement.enabled = refine;
  config.measurement.max_scan_cells = o.max_cells;
  const std::size_t threads = o.threads;
  config.num_particles = particles;
  config.num_threads = threads;
  steadymap::NdtMcl mcl(config, archive);
  mcl.initialize_gaussian(drive[0], steadymap::GaussianInit{0.3, 0.03});
  Row row;
  row.method = "ndt-mcl " + std::to_string(particles) + " particles, " + std::to_string(threads) + " threads, " +
               std::to_string(o.max_cells) + " cells" + (refine ? ", refined" : "");
  row.particles = particles;
  std::vector<Pose2> est;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_ms();
    if (k > 0) mcl.predict(odometry[k - 1]);
    const steadymap::LocalizationResult r = mcl.update(scans[k]);
    row.timing.cpu_ms.push_back(process_cpu_ms() - c0);
    row.timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    est.push_back(r.pose);
    row.lost += r.status == steadymap::LocalizationStatus::kLost;
  }
  row.scans = row.associated = scans.size();
  row.ate_xy = ate_rmse(est, drive, 0);
  return row;
}

Row run_pcl(const std::string& archive, const std::vector<Eigen::Isometry3d>& drive,
            const std::vector<Eigen::Isometry3d>& odometry, const std::vector<std::vector<Eigen::Vector3f>>& scans,
            double resolution, const Options& o) {
  // Target: the mean of every occupied cell with a Gaussian (what the archive holds).
  steadymap::bench::PclNdtSettings settings;
  settings.resolution = resolution;
  settings.source_leaf = o.pcl_leaf;
  steadymap::bench::PclNdt ndt(steadymap::bench::map_cell_means(archive), settings);
  Row row;
  row.method = "pcl ndt " + steadymap::bench::pcl_label(settings);
  row.is_pcl = true;
  std::vector<Pose2> est;
  Eigen::Isometry3d T = drive[0];
  for (std::size_t k = 0; k < scans.size(); ++k) {
    if (k > 0) T = T * odometry[k - 1];  // odometry as the initial guess
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_ms();
    T = ndt.align(scans[k], T);
    row.timing.cpu_ms.push_back(process_cpu_ms() - c0);
    row.timing.wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    est.push_back(steadymap::to_pose2(T));
  }
  row.scans = row.associated = scans.size();
  row.ate_xy = ate_rmse(est, drive, 0);
  return row;
}

int run_toy_world(const Options& o) {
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
  for (std::size_t n : o.particles) {
    for (std::size_t refine : o.refine) rows.push_back(run_mcl(archive, drive, odometry, scans, n, refine != 0, o));
  }
  for (double res : o.pcl ? o.pcl_resolutions : std::vector<double>{}) {
    rows.push_back(run_pcl(archive, drive, odometry, scans, res, o));
  }
  steadymap::bench::report(rows, o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = steadymap::bench::parse_options(argc, argv);
  try {
    return o.map.empty() ? run_toy_world(o) : steadymap::bench::run_real_traversal(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_localization: %s\n", e.what());
    return 1;
  }
}
