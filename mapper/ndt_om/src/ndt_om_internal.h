#pragma once
// Private state of NdtOmBuilder, shared by its two source files.
#include <array>
#include <memory>
#include <vector>

#include <tbb/task_arena.h>

#include "steadymap/formats/core/flat_table.h"
#include "steadymap/ndt_om/block_map.h"
#include "steadymap/ndt_om/free_space.h"
#include "steadymap/ndt_om/ndt_om_builder.h"

namespace steadymap {

/// Free-space updates are summed in this fixed point so that sums are exact and order-free.
inline constexpr double kFixedPointScale = 16777216.0;  // 2^24

/// One cell of the current scan: its fused points and the ray bundle aimed into it.
struct ScanCell {
  explicit ScanCell(const Eigen::Vector3d& center) : kept(center) {}
  PointBatch kept;                                    ///< Points in δm.
  std::array<std::uint32_t, 3> classes{};             ///< Of the kept points, when classes are known.
  Eigen::Vector3d ray_sum = Eigen::Vector3d::Zero();  ///< Sum of the end points of carving rays [m, world].
  std::uint32_t rays = 0;
};

struct Ray {
  Eigen::Vector3d end_world;
  std::uint32_t weight;  ///< Rays this one stands for.
};

/// The free-space updates one scan makes in one map block. Only cells whose bit is set in
/// `touched` are valid (a fresh block costs one word to reset, not 1 KB).
struct LocalBlock {
  struct Cell {
    std::uint32_t weight;   ///< Rays that crossed the cell.
    std::int32_t gaussian;  ///< Index into CarveWorker::gaussians, −1 without one.
  };
  std::uint32_t map_block = BlockMap::kNone;    ///< The map's block (if it existed before the scan or was made for it).
  bool merged = false;                          ///< Summed into another worker's block: not applied from here.
  std::uint64_t touched = 0;                    ///< Bit c: cell c was crossed.
  std::array<Cell, kBlockCells> cells;
  std::array<std::int64_t, kBlockCells> fixed;  ///< Σ Gaussian-aware updates · 2^24.
  void reset() {
    merged = false;
    touched = 0;
  }
};

/// Calls f(c) for every set bit c of mask, in increasing order.
template <class F>
void for_each_bit(std::uint64_t mask, F&& f) {
  while (mask) {
    f(__builtin_ctzll(mask));
    mask &= mask - 1;
  }
}

/// Scan-local state of one traversal thread.
struct CarveWorker {
  FlatIndex index;
  std::vector<LocalBlock> blocks;  ///< The first index.size() are in use.
  std::vector<RayGaussian> gaussians;
  std::uint64_t visits = 0;
  std::uint64_t free_updates = 0;
  std::vector<std::pair<std::uint32_t, int>> touched;  ///< Cells this worker marked touched (apply phase).
  std::vector<std::uint32_t> released;                 ///< Statistics this worker detached (apply phase).
  void clear() {
    index.clear();
    gaussians.clear();
    visits = free_updates = 0;
    touched.clear();
    released.clear();
  }
  /// The local block for packed block key b (fresh blocks are reset and linked to the map's).
  std::uint32_t local_block(std::uint64_t b, const BlockMap& map) {
    bool inserted = false;
    const std::uint32_t i = index.find_or_insert(b, &inserted);
    if (inserted) {
      if (blocks.size() <= i) blocks.resize(i + 1);
      blocks[i].reset();
      blocks[i].map_block = map.find_block(b);
    }
    return i;
  }
};

struct NdtOmBuilder::Impl {
  explicit Impl(const NdtOmConfig& c) : config(c), map(c.voxel_size, c.tiling) {}
  NdtOmConfig config;
  BuilderCounters counters;
  BlockMap map;

  FlatIndex scan_index;
  std::vector<ScanCell> scan_cells;
  std::vector<Ray> rays;
  std::vector<Ray> rays_negative_x;  // scratch for splitting rays between two workers
  std::vector<CarveWorker> workers;  // 1, or 2 when num_threads > 1
  std::size_t split = 0;             // rays[0, split) go to worker 0, the rest to worker 1
  std::unique_ptr<tbb::task_arena> arena;

  void bin(const MapScan& scan);
  void carve(const Eigen::Vector3d& origin_world, std::size_t first, std::size_t last, CarveWorker* worker) const;
  void carve_all(const Eigen::Vector3d& origin_world);
  void merge_workers(const Eigen::Vector3d& origin_world);
  void apply_free(CarveWorker* worker);
  void apply_free_all();
  void apply_hits();
  float clamp(double log_odds) const;
};

}  // namespace steadymap
