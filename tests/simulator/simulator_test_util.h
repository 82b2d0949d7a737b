#pragma once
// Shared by the simulator tests: one simulated "test" data set per test binary (generated once),
// a reader for .truth files and voxel sets of world-frame points by true class.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "steadymap/formats/io/tum.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/simulate.h"
#include "test_util.h"

namespace steadymap::test {

/// The data set of `config`, written once per build of the test binary and shared by its test
/// processes (ctest runs each test alone): the folder name carries the binary's modification
/// time, a process that finds it complete reuses it, writers race safely through a rename.
inline std::filesystem::path shared_data_set(const sim::SimulationConfig& config) {
  namespace fs = std::filesystem;
  const auto built = static_cast<unsigned long long>(fs::last_write_time("/proc/self/exe").time_since_epoch().count());
  const fs::path root = fs::path(STEADYMAP_BINARY_DIR) / "test_scratch";
  const fs::path dir = root / ("simulated_" + config.preset + "_" + std::to_string(built));
  if (fs::exists(dir / "preset.json")) return dir;
  fs::create_directories(root);
  for (const auto& e : fs::directory_iterator(root)) {  // data sets of earlier builds
    const std::string name = e.path().filename().string();
    if (name.rfind("simulated_" + config.preset + "_", 0) == 0 && e.path() != dir && name.find(".tmp") == std::string::npos) {
      std::error_code ec;
      fs::remove_all(e.path(), ec);
    }
  }
  const fs::path tmp = root / (dir.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  sim::simulate(config, tmp.string());
  std::error_code ec;
  fs::rename(tmp, dir, ec);
  if (ec) fs::remove_all(tmp);  // another process finished first: same bytes
  return dir;
}

/// The "test" preset written once into the build tree; the generator's objects kept for comparison.
class SimulatedData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = std::make_unique<sim::SimulationConfig>(sim::preset_config("test"));
    dir_ = shared_data_set(*config_);
    town_ = std::make_unique<sim::Town>(sim::build_town(config_->town, config_->seed));
    specs_ = sim::traversal_specs(*config_);
    for (const sim::TraversalSpec& s : specs_) traversals_.push_back(std::make_unique<sim::Traversal>(*town_, *config_, s));
  }
  static void TearDownTestSuite() {
    traversals_.clear();
    town_.reset();
    config_.reset();
  }
  static const std::filesystem::path& dir() { return dir_; }
  static const sim::TraversalSpec& spec(int i) { return specs_.at(static_cast<std::size_t>(i)); }
  static std::filesystem::path folder(int i) { return dir_ / spec(i).name; }
  static const sim::Traversal& traversal(int i) { return *traversals_.at(static_cast<std::size_t>(i)); }

 private:
  static inline std::unique_ptr<sim::SimulationConfig> config_;
  static inline std::filesystem::path dir_;
  static inline std::unique_ptr<sim::Town> town_;
  static inline std::vector<sim::TraversalSpec> specs_;
  static inline std::vector<std::unique_ptr<sim::Traversal>> traversals_;
};

struct TruthPoint {
  int cls = 0;  ///< 0 S, 1 E, 2 D
  int id = 0;   ///< true SemanticKITTI id
};

/// A .truth file: 3 bytes per point (uint8 class, uint16 LE id).
inline std::vector<TruthPoint> read_truth(const std::filesystem::path& path) {
  const std::vector<char> b = read_bytes(path);
  EXPECT_EQ(b.size() % 3, 0u) << path;
  std::vector<TruthPoint> out(b.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].cls = static_cast<std::uint8_t>(b[3 * i]);
    out[i].id = static_cast<std::uint8_t>(b[3 * i + 1]) | (static_cast<std::uint8_t>(b[3 * i + 2]) << 8);
  }
  return out;
}

/// Line `index` (0-based) of a text file.
inline std::string first_line(const std::filesystem::path& path, int index = 0) {
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i <= index; ++i) std::getline(in, line);
  return line;
}

using VoxelSet = std::unordered_set<std::int64_t>;

inline std::int64_t voxel_key(long x, long y, long z) {
  return ((x & 0xFFFFF) << 40) | ((y & 0xFFFFF) << 20) | (z & 0xFFFFF);
}

/// World-frame points of a traversal (all scans, truth poses) as 0.3 m voxels by true class, and
/// the 2 m ground cells that were seen (points within 25 m of the sensor only).
struct ClassVoxels {
  VoxelSet static_structure, semi_static, seen;
};

inline ClassVoxels world_voxels(const std::filesystem::path& folder) {
  ClassVoxels out;
  const Trajectory poses = read_tum((folder / "truth/poses_velodyne.tum").string());
  for (const StampedPose& p : poses.poses()) {
    const std::string stamp = std::to_string(p.stamp_us);
    const std::vector<char> bin = read_bytes(folder / "velodyne_left" / (stamp + ".bin"));
    const std::vector<TruthPoint> truth = read_truth(folder / "truth/velodyne_left" / (stamp + ".truth"));
    const std::size_t n = bin.size() / 16;
    const float* f = reinterpret_cast<const float*>(bin.data());
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d q_sensor(f[i], f[n + i], f[2 * n + i]);
      if (q_sensor.head<2>().norm() > 25.0) continue;
      const Eigen::Vector3d q = p.T_world_body * q_sensor;
      const long x = std::lround(std::floor(q.x() / 0.3)), y = std::lround(std::floor(q.y() / 0.3)), z = std::lround(std::floor(q.z() / 0.3));
      out.seen.insert(voxel_key(x / 7, y / 7, 0));
      const int id = truth[i].id;
      const bool ground = id == 40 || id == 44 || id == 48 || id == 60 || id == 72;
      if (truth[i].cls == 0 && !ground) out.static_structure.insert(voxel_key(x, y, z));
      if (truth[i].cls == 1) out.semi_static.insert(voxel_key(x, y, z));
    }
  }
  return out;
}

/// Share of the voxels of `a` (in ground cells seen by both) with no voxel of `b` within one voxel.
inline double unmatched_share(const VoxelSet& a, const VoxelSet& b, const VoxelSet& seen_a, const VoxelSet& seen_b) {
  std::size_t total = 0, unmatched = 0;
  for (std::int64_t k : a) {
    auto field = [&](int shift) {
      long v = static_cast<long>((k >> shift) & 0xFFFFF);
      return v >= (1 << 19) ? v - (1 << 20) : v;
    };
    const long x = field(40), y = field(20), z = field(0);
    const std::int64_t cell = voxel_key(x / 7, y / 7, 0);
    if (!seen_a.count(cell) || !seen_b.count(cell)) continue;
    ++total;
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) found = b.count(voxel_key(x + dx, y + dy, z + dz)) > 0;
    unmatched += !found;
  }
  return total ? static_cast<double>(unmatched) / total : 1.0;
}

}  // namespace steadymap::test
