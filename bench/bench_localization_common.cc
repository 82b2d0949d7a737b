// Options, timings, the report and the PCL target of bench_localization (both modes).
#include "bench_localization_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <numeric>
#include <sstream>

#include "steadymap/formats/io/archive.h"

namespace steadymap::bench {
namespace {

constexpr const char* kUsage =
    "usage: bench_localization [--particles 250,500,1000] [--threads 2] [--scans N] [--rate 20]\n"
    "                          [--max-cells 150] [--refine 1|0|0,1] [--pcl 0|1] [--pcl-resolution 2.0[,1.0]] [--pcl-leaf 1.0]\n"
    "                          [--json FILE]\n"
    "  toy world (default):    [--azimuths 1800]\n"
    "  real traversal:         --map MAP.h5 --traversal DIR --reference GT.tum [--extrinsics DIR]\n"
    "                          [--odometry auto|ins|reference] [--odo-scale-error 0.02]\n"
    "                          [--odo-yaw-bias 0.01] [--deskew 0|1] [--scan-period 0.05]\n";

template <typename T, typename Parse>
std::vector<T> parse_list(const std::string& value, Parse parse) {
  std::vector<T> out;
  std::stringstream ss(value);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(parse(item));
  return out;
}

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "bench_localization: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}

/// Applies one "--key value" pair; false when the key is unknown.
bool apply(Options& o, const std::string& key, const std::string& value) {
  const auto to_size = [](const std::string& s) { return static_cast<std::size_t>(std::stoul(s)); };
  const auto to_double = [](const std::string& s) { return std::stod(s); };
  if (key == "--particles") o.particles = parse_list<std::size_t>(value, to_size);
  else if (key == "--threads") o.threads = to_size(value);
  else if (key == "--scans") o.scans = to_size(value);
  else if (key == "--rate") o.rate_hz = to_double(value);
  else if (key == "--json") o.json = value;
  else if (key == "--pcl") o.pcl = value != "0";
  else if (key == "--max-cells") o.max_cells = to_size(value);
  else if (key == "--refine") {
    o.refine = parse_list<std::size_t>(value, to_size);
    for (std::size_t r : o.refine) {
      if (r > 1) usage_error("--refine: expected 0, 1 or 0,1, found " + value);
    }
  }
  else if (key == "--pcl-resolution") o.pcl_resolutions = parse_list<double>(value, to_double);
  else if (key == "--pcl-leaf") o.pcl_leaf = to_double(value);
  else if (key == "--azimuths") o.azimuths = std::stoi(value);
  else if (key == "--map") o.map = value;
  else if (key == "--traversal") o.traversal = value;
  else if (key == "--reference") o.reference = value;
  else if (key == "--extrinsics") o.extrinsics = value;
  else if (key == "--odometry") o.odometry = value;
  else if (key == "--odo-scale-error") o.odo_scale_error = to_double(value);
  else if (key == "--odo-yaw-bias") o.odo_yaw_bias = to_double(value);
  else if (key == "--deskew") o.deskew = value != "0";
  else if (key == "--scan-period") o.scan_period_s = to_double(value);
  else return false;
  return true;
}

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << v;
  return s.str();
}

const Row* mcl_row(const std::vector<Row>& rows, std::size_t particles) {
  for (const Row& r : rows) {
    if (!r.is_pcl && r.particles == particles) return &r;
  }
  return nullptr;
}

void print_ratios(const std::vector<Row>& rows) {
  const Row* mcl = mcl_row(rows, 500);
  if (!mcl) return;
  for (const Row& r : rows) {
    if (!r.is_pcl) continue;
    std::printf("ratio PCL / NDT-MCL(500): %.2f (wall), %.2f (cpu, all threads)  [%s]\n",
                Timing::mean(r.timing.wall_ms) / Timing::mean(mcl->timing.wall_ms),
                Timing::mean(r.timing.cpu_ms) / Timing::mean(mcl->timing.cpu_ms), r.method.c_str());
  }
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  if (argc % 2 == 0) usage_error(std::string("option ") + argv[argc - 1] + " has no value");
  for (int i = 1; i + 1 < argc; i += 2) {
    try {
      if (!apply(o, argv[i], argv[i + 1])) usage_error(std::string("unknown option ") + argv[i]);
    } catch (const std::logic_error&) {  // std::stoul / std::stod
      usage_error(std::string(argv[i]) + ": expected a number, found '" + argv[i + 1] + "'");
    }
  }
  if (!o.map.empty() && (o.traversal.empty() || o.reference.empty())) {
    usage_error("--map needs --traversal and --reference");
  }
  return o;
}

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double Timing::mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double Timing::percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

void report(const std::vector<Row>& rows, const Options& o) {
  const double period_ms = 1e3 / o.rate_hz;
  std::printf("%-58s %9s %9s %9s %9s %8s %8s %6s\n", "method", "mean ms", "p95 ms", "cpu ms", "RT factor", "ATE m",
              "ATE xy m", "lost");
  std::ostringstream json;
  json << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double mean = Timing::mean(r.timing.wall_ms), p95 = Timing::percentile(r.timing.wall_ms, 0.95);
    const double cpu = Timing::mean(r.timing.cpu_ms);
    std::printf("%-58s %9.3f %9.3f %9.3f %9.1f %8s %8s %6zu\n", r.method.c_str(), mean, p95, cpu, period_ms / mean,
                fmt(r.ate, "%.3f").c_str(), fmt(r.ate_xy, "%.3f").c_str(), r.lost);
    json << "  {\"method\": \"" << r.method << "\", \"mean_ms\": " << mean << ", \"p95_ms\": " << p95
         << ", \"cpu_ms\": " << cpu << ", \"real_time_factor\": " << period_ms / mean
         << ", \"ate_rmse_m\": " << json_number(r.ate) << ", \"ate_xy_rmse_m\": " << json_number(r.ate_xy)
         << ", \"scans\": " << r.scans << ", \"associated\": " << r.associated << ", \"lost\": " << r.lost << "}"
         << (i + 1 < rows.size() ? ",\n" : "\n");
  }
  json << "]\n";
  print_ratios(rows);
  if (!o.json.empty()) std::ofstream(o.json) << json.str();
}

std::string pcl_label(const PclNdtSettings& settings) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(res %.1f m, scan leaf %.1f m, 1 thread)", settings.resolution, settings.source_leaf);
  return buf;
}

std::vector<Eigen::Vector3f> map_cell_means(const std::string& archive) {
  const ArchiveReader reader(archive);
  const ArchiveMetadata& m = reader.metadata();
  std::vector<Eigen::Vector3f> means;
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      if (s.cells[i].log_odds > 0.0f && s.cells[i].n >= m.gaussian.min_points) {
        means.push_back(s.cells[i].mean_world(s.keys[i], m.voxel_size).cast<float>());
      }
    }
  }
  return means;
}

}  // namespace steadymap::bench
