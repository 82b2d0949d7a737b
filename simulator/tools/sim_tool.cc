// Developer tool for looking at simulated data (built with the simulator, not a test):
//   sim_tool render <traversal dir> <out.png> [metres per pixel] [scan stride] [x y half-size]
//       top-down picture of the traversal's points in the world frame (truth poses), coloured by
//       true class: ground grey by kind, buildings brown, vegetation green, poles/signs white,
//       parked vehicles orange, moving vehicles red, people magenta; the driven path blue.
//   sim_tool bench <preset> [scans]   time generate_scan on the first traversal of a preset.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "steadymap/converters/png.h"
#include "steadymap/formats/io/tum.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/robotcar.h"
#include "steadymap/simulator/town.h"
#include "steadymap/simulator/traversal.h"

namespace fs = std::filesystem;
using namespace steadymap;

namespace {

std::vector<char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void colour_of(int cls, int id, std::uint8_t* rgb) {
  auto set = [&](int r, int g, int b) { rgb[0] = r; rgb[1] = g; rgb[2] = b; };
  if (cls == 2) return set(255, 30, 30);
  if (id == 30 || id == 254) return set(255, 0, 255);
  if (cls == 1) return set(255, 150, 0);
  switch (id) {
    case 40: return set(70, 70, 70);
    case 44: return set(90, 90, 130);
    case 48: return set(130, 130, 130);
    case 60: return set(230, 230, 120);
    case 72: return set(110, 90, 60);
    case 50: return set(200, 120, 80);
    case 51: return set(150, 150, 255);
    case 70: return set(40, 200, 40);
    case 71: return set(120, 80, 20);
    case 80: case 81: return set(255, 255, 255);
    default: return set(0, 255, 255);
  }
}

int render(const fs::path& dir, const std::string& out, double mpp, int stride, const double* window) {
  const Trajectory poses = read_tum((dir / "truth/poses_velodyne.tum").string());
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const auto& p : poses.poses())
    for (int i = 0; i < 2; ++i) {
      lo[i] = std::min(lo[i], p.T_world_body.translation()[i] - 70);
      hi[i] = std::max(hi[i], p.T_world_body.translation()[i] + 70);
    }
  if (window) {  // x, y, half size (world frame)
    for (int i = 0; i < 2; ++i) {
      lo[i] = window[i] - window[2];
      hi[i] = window[i] + window[2];
    }
  }
  const int W = static_cast<int>((hi[1] - lo[1]) / mpp), H = static_cast<int>((hi[0] - lo[0]) / mpp);
  std::vector<std::uint8_t> img(static_cast<std::size_t>(W) * H * 3, 0);
  std::vector<float> top(static_cast<std::size_t>(W) * H, 1e9f);  // highest point wins (z down: smallest z)
  auto plot = [&](double x, double y, double z, const std::uint8_t* rgb) {
    const int px = static_cast<int>((y - lo[1]) / mpp), py = static_cast<int>((hi[0] - x) / mpp);  // north up, east right
    if (px < 0 || py < 0 || px >= W || py >= H) return;
    const std::size_t i = static_cast<std::size_t>(py) * W + px;
    if (z > top[i]) return;
    top[i] = static_cast<float>(z);
    for (int c = 0; c < 3; ++c) img[3 * i + c] = rgb[c];
  };
  std::size_t k = 0, total = 0;
  for (const auto& p : poses.poses()) {
    if (k++ % static_cast<std::size_t>(stride) != 0) continue;
    const std::string stamp = std::to_string(p.stamp_us);
    const std::vector<char> bin = slurp(dir / "velodyne_left" / (stamp + ".bin"));
    const std::vector<char> truth = slurp(dir / "truth/velodyne_left" / (stamp + ".truth"));
    const std::size_t n = bin.size() / 16;
    const float* f = reinterpret_cast<const float*>(bin.data());
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d q = p.T_world_body * Eigen::Vector3d(f[i], f[n + i], f[2 * n + i]);
      const int cls = static_cast<std::uint8_t>(truth[3 * i]);
      const int id = static_cast<std::uint8_t>(truth[3 * i + 1]) | (static_cast<std::uint8_t>(truth[3 * i + 2]) << 8);
      std::uint8_t rgb[3];
      colour_of(cls, id, rgb);
      plot(q.x(), q.y(), q.z(), rgb);
    }
    total += n;
  }
  const std::uint8_t blue[3] = {0, 120, 255};
  for (const auto& p : poses.poses()) plot(p.T_world_body.translation().x(), p.T_world_body.translation().y(), -1e8, blue);
  FILE* fp = std::fopen(out.c_str(), "wb");
  std::string error = "cannot create the file";
  const bool ok = fp && encode_png(fp, {img.data(), static_cast<std::uint32_t>(W), static_cast<std::uint32_t>(H), 3}, {}, &error);
  if (fp) std::fclose(fp);
  if (!ok) {
    std::cerr << "cannot write " << out << ": " << error << "\n";
    return 1;
  }
  std::cout << "rendered " << total << " points of " << (k + stride - 1) / stride << " scans into " << out << " (" << W << "x" << H << ")\n";
  return 0;
}

int bench(const std::string& preset, int scans) {
  const sim::SimulationConfig config = sim::preset_config(preset);
  auto t0 = std::chrono::steady_clock::now();
  const sim::Town town = sim::build_town(config.town, config.seed);
  auto t1 = std::chrono::steady_clock::now();
  const sim::Traversal trav(town, config, sim::traversal_specs(config).front());
  auto t2 = std::chrono::steady_clock::now();
  sim::CastScratch scratch;
  std::size_t points = 0;
  trav.generate_scan(0, scratch);  // warms the own-vehicle mask
  auto t3 = std::chrono::steady_clock::now();
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(scans), trav.scans().size());
  for (std::size_t k = 0; k < n; ++k) points += trav.generate_scan(k * (trav.scans().size() / n), scratch).valid_count();
  auto t4 = std::chrono::steady_clock::now();
  double stopped = 0.0;
  int stops = 0;
  bool was_moving = true;
  for (double t = 0.0; t < trav.duration(); t += 0.1) {
    const bool moving = trav.ego_speed(t) > 0.2;
    stopped += moving ? 0.0 : 0.1;
    stops += (was_moving && !moving);
    was_moving = moving;
  }
  if (std::getenv("SIM_SPEEDS")) {
    for (double t = 0.0; t < trav.duration(); t += 1.0) std::cout << static_cast<int>(t) << ":" << trav.ego_speed(t) << " ";
    std::cout << "\n";
  }
  std::cout << "ego: mean speed " << trav.distance_driven() / trav.duration() << " m/s, " << stops << " stops, "
            << stopped << " s stopped; traffic " << trav.traffic().size() << ", people " << trav.pedestrians().size()
            << ", parked " << trav.parked().size() << "\n";
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::cout << "town " << ms(t0, t1) << " ms (" << town.primitives.size() << " primitives, " << town.bays.size()
            << " bays, route " << town.route.length() << " m), traversal " << ms(t1, t2) << " ms (" << trav.scans().size()
            << " scans, " << trav.duration() << " s, " << trav.distance_driven() << " m), first scan " << ms(t2, t3)
            << " ms, " << ms(t3, t4) / n << " ms/scan, " << points / n << " points/scan\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "render" && argc >= 4) {
    double window[3] = {0, 0, 0};
    if (argc > 8) {
      for (int i = 0; i < 3; ++i) window[i] = std::stod(argv[6 + i]);
    }
    return render(argv[2], argv[3], argc > 4 ? std::stod(argv[4]) : 0.2, argc > 5 ? std::stoi(argv[5]) : 10,
                  argc > 8 ? window : nullptr);
  }
  if (cmd == "bench" && argc >= 3) return bench(argv[2], argc > 3 ? std::stoi(argv[3]) : 20);
  std::cerr << "usage: sim_tool render DIR OUT.png [m/px] [stride] [x y half] | sim_tool bench PRESET [scans]\n";
  return 2;
}
