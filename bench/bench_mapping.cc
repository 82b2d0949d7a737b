// bench_mapping: the NDT-OM builder against octomap::OcTree::insertPointCloud on the same scans
// (same world points, sensor origins, 0.6 m resolution and max range), and the partition's time.
//   bench_mapping [--sim TRAVERSAL_DIR] [--sim-scans N] [--repeat N]
// Data: the 65 real RobotCar scans of ../shared/data with their ground-truth poses, and a
// simulated traversal when given (its labels also time the partition f_d).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include <octomap/octomap.h>

#include "steadymap/ndt_om/ndt_om_builder.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/map_build.h"
#include "steadymap/pipeline/scan_preparer.h"

using namespace steadymap;

namespace {

struct Data {
  std::string name;
  std::vector<MapScan> scans;
  std::vector<std::vector<std::uint32_t>> labels;
  std::vector<double> partition_ms;  // per scan, when labels exist
  std::size_t points = 0;
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// Scans placed exactly as `steadymap build` places them (ground-truth poses, deskewed); with
/// labels, the partition (semantic + dynamic filter) is run and timed scan by scan.
Data load(const std::string& dir, std::uint64_t max_scans) {
  BuildOptions o;
  o.traversals = {dir};
  o.max_scans = max_scans;
  const build::Plan plan = build::make_plan(o);
  MapperConfig c;
  c.partition.semantic_filter = plan.traversals[0].labelled;
  c.partition.dynamic_filter = plan.traversals[0].labelled;
  build::ScanPreparer prep(plan, c, LabelTable::semantickitti());
  Data d;
  d.name = plan.traversals[0].name;
  for (std::uint64_t g = 0; g < plan.total_scans; ++g) {
    build::PreparedScan ps;
    prep.prepare(g, false, &ps);
    d.points += ps.scan.points_world.size();
    if (c.partition.dynamic_filter) d.partition_ms.push_back(ps.partition_ms);
    ps.scan.classes.clear();  // time the map alone: every point, as a baseline map
    d.scans.push_back(std::move(ps.scan));
  }
  return d;
}

struct Timing {
  double wall = 1e30, cpu = 1e30;
  std::size_t cells = 0, memory = 0;
  BuilderCounters counters;
};

Timing time_ndt(const Data& d, int threads, int repeat) {
  Timing t;
  for (int r = 0; r < repeat; ++r) {
    NdtOmConfig c;
    c.num_threads = threads;
    NdtOmBuilder b(c);
    const double c0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    for (const MapScan& s : d.scans) b.insert(s);
    t.wall = std::min(t.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    t.cpu = std::min(t.cpu, cpu_seconds() - c0);
    t.cells = b.cells_in_memory();
    t.memory = b.memory_bytes();
    t.counters = b.counters();
  }
  return t;
}

Timing time_octomap(const Data& d, double max_range, int repeat) {
  Timing t;
  for (int r = 0; r < repeat; ++r) {
    octomap::OcTree tree(0.6);
    std::vector<octomap::Pointcloud> clouds(d.scans.size());  // converted outside the timing
    for (std::size_t k = 0; k < d.scans.size(); ++k) {
      for (const Eigen::Vector3d& p : d.scans[k].points_world) clouds[k].push_back(p.x(), p.y(), p.z());
    }
    const double c0 = cpu_seconds();
    const auto w0 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < d.scans.size(); ++k) {
      const Eigen::Vector3d& o = d.scans[k].origin_world;
      tree.insertPointCloud(clouds[k], octomap::point3d(o.x(), o.y(), o.z()), max_range);
    }
    t.wall = std::min(t.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    t.cpu = std::min(t.cpu, cpu_seconds() - c0);
    t.cells = tree.size();
    t.memory = tree.memoryUsage();
  }
  return t;
}

void row(const char* what, const Data& d, const Timing& t, double ratio_base) {
  const double n = static_cast<double>(d.scans.size());
  std::printf("| %-24s | %8.1f | %10.2f | %8.1f | %9.0f | %7.1f | %6.2fx |\n", what, n / t.wall, d.points / t.wall / 1e6,
              n / t.cpu, t.cells / 1e3, t.memory / 1e6, ratio_base > 0 ? ratio_base / t.wall : 1.0);
}

void report(const Data& d, int repeat) {
  const double max_range = OccupancyParams{}.max_ray_length;
  std::printf("\n%s: %zu scans, %.0f points/scan, voxel 0.6 m, max range %.0f m, best of %d runs\n", d.name.c_str(),
              d.scans.size(), static_cast<double>(d.points) / d.scans.size(), max_range, repeat);
  std::printf("| %-24s | %8s | %10s | %8s | %9s | %7s | %7s |\n", "method", "scans/s", "Mpoints/s", "scans/s", "cells k",
              "mem MB", "vs oct");
  std::printf("| %-24s | %8s | %10s | %8s | %9s | %7s | %7s |\n", "", "(wall)", "(wall)", "(1 CPU)", "", "", "(wall)");
  const Timing oct = time_octomap(d, max_range, repeat);
  const Timing one = time_ndt(d, 1, repeat), two = time_ndt(d, 2, repeat);
  row("octomap insertPointCloud", d, oct, 0);
  row("NDT-OM builder, 1 thread", d, one, oct.wall);
  row("NDT-OM builder, 2 threads", d, two, oct.wall);
  const BuilderCounters& k = one.counters;
  std::printf("NDT-OM per scan: %.0f rays (bundles), %.0f voxel visits, %.0f distinct free cells\n",
              static_cast<double>(k.rays) / k.scans, static_cast<double>(k.voxels_traversed) / k.scans,
              static_cast<double>(k.free_cell_updates) / k.scans);
  std::printf("real time at 20 Hz: NDT-OM %.1fx (1 thread), %.1fx (2 threads); OctoMap %.1fx\n",
              d.scans.size() / one.wall / 20.0, d.scans.size() / two.wall / 20.0, d.scans.size() / oct.wall / 20.0);
  if (!d.partition_ms.empty()) {
    std::vector<double> ms = d.partition_ms;
    std::sort(ms.begin(), ms.end());
    double mean = 0;
    for (double m : ms) mean += m;
    mean /= ms.size();
    std::printf("partition f_d (semantic + dynamic filter): %.2f ms/scan mean, %.2f ms p95, %.2f ms max\n", mean,
                ms[ms.size() * 95 / 100], ms.back());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string sim;
  std::uint64_t sim_scans = 600;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sim") && i + 1 < argc) sim = argv[++i];
    else if (!std::strcmp(argv[i], "--sim-scans") && i + 1 < argc) sim_scans = std::stoull(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::stoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_mapping [--sim TRAVERSAL_DIR] [--sim-scans N] [--repeat N]\n");
      return 2;
    }
  }
  try {
    report(load(std::string(STEADYMAP_SHARED_DATA) + "/oxford_radar_robotcar_2019-01-10-14-36-48-partial", 0), repeat);
    if (!sim.empty()) report(load(sim, sim_scans), repeat);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mapping: %s\n", e.what());
    return 2;
  }
  std::printf("peak RSS of this process: %.0f MB\n", peak_rss_mb());
  return 0;
}
