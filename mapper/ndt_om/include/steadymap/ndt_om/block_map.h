#pragma once
// The cells of the map while it is being built. Cells are grouped in dense blocks of 4 × 4 × 4
// voxels found through a hash table, so a ray walking from cell to cell stays inside one block for
// several steps and touches few cache lines. Per cell a block stores the occupancy log-odds and the
// index of the cell's point statistics (NdtCell) in a shared pool; cells that rays crossed but no
// point hit ("free cells") cost 8 bytes. The block's log-odds is authoritative; NdtCell::log_odds is
// filled when cells are exported. Each touched cell is counted in the tile (submap) holding its
// centre, so finished submaps can be taken out.
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/flat_table.h"
#include "steadymap/formats/core/ndt_cell.h"
#include "steadymap/formats/core/packed_key.h"

namespace steadymap {

inline constexpr int kBlockCells = 64;  ///< 4 × 4 × 4 voxels.

/// Packed key of the block holding cell k (floor(k / 4) per axis).
inline std::uint64_t block_key_of(const CellKey& k) { return pack_key({k.x >> 2, k.y >> 2, k.z >> 2}); }
/// Index of cell k inside its block.
inline int cell_in_block(const CellKey& k) { return (k.x & 3) | ((k.y & 3) << 2) | ((k.z & 3) << 4); }
/// Cell key of cell `c` of the block with packed key b.
inline CellKey cell_of_block(std::uint64_t b, int c) {
  const CellKey base = unpack_key(b);
  return {base.x * 4 + (c & 3), base.y * 4 + ((c >> 2) & 3), base.z * 4 + ((c >> 4) & 3)};
}

class BlockMap {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};     ///< No block / touched cell without statistics.
  static constexpr std::uint32_t kUntouched = kNone - 1;        ///< Cell never touched.
  struct Block {
    std::array<float, kBlockCells> log_odds;
    std::array<std::uint32_t, kBlockCells> stats;  ///< kUntouched, kNone, or index into the pool.
  };

  BlockMap(double voxel_size, const Tiling& tiling) : voxel_size_(voxel_size), tiling_(tiling) {}

  /// Index of the block with packed key b, or kNone.
  std::uint32_t find_block(std::uint64_t b) const { return index_.find(b); }
  /// Index of the block, created (all cells untouched) when absent. Indices stay valid until take_tile.
  std::uint32_t block(std::uint64_t b);
  Block& at(std::uint32_t block_index) { return blocks_[block_index]; }
  const Block& at(std::uint32_t block_index) const { return blocks_[block_index]; }
  std::uint64_t key_of_block(std::uint32_t block_index) const { return index_.key(block_index); }

  /// Marks a cell touched (log-odds 0, no statistics) if it was not.
  void touch(std::uint32_t block_index, int c) {
    if (blocks_[block_index].stats[c] != kUntouched) return;
    blocks_[block_index].stats[c] = kNone;
    count_cell(block_index, c);
  }
  /// For parallel updates of disjoint blocks: marks a cell touched and returns true if it was not;
  /// the caller must then call count_touched(b, c) from one thread.
  bool mark_touched(std::uint32_t block_index, int c) {
    if (blocks_[block_index].stats[c] != kUntouched) return false;
    blocks_[block_index].stats[c] = kNone;
    return true;
  }
  void count_touched(std::uint32_t block_index, int c) { count_cell(block_index, c); }
  /// For parallel updates: detaches a cell's statistics and returns their pool index (kNone if it
  /// had none); the caller must then call recycle(index) from one thread.
  std::uint32_t detach_stats(std::uint32_t block_index, int c) {
    std::uint32_t& s = blocks_[block_index].stats[c];
    if (s == kNone || s == kUntouched) return kNone;
    const std::uint32_t index = s;
    s = kNone;
    return index;
  }
  void recycle(std::uint32_t stats_index) { free_pool_.push_back(stats_index); }
  /// The cell's statistics, allocated empty (and the cell touched) on first use.
  NdtCell& stats_of(std::uint32_t block_index, int c);
  const NdtCell& pool(std::uint32_t stats_index) const { return pool_[stats_index]; }
  /// Drops a cell's statistics; it keeps its log-odds.
  void release_stats(std::uint32_t block_index, int c);

  /// Tiles holding touched cells, with their cell counts.
  const std::map<TileKey, std::size_t>& tile_cells() const { return tile_cells_; }
  std::size_t cells() const;
  std::size_t cells_with_points() const { return pool_.size() - free_pool_.size(); }
  std::size_t memory_bytes() const;

  /// Calls f(cell key, log_odds, const NdtCell* or nullptr) for every touched cell of a tile.
  template <class F>
  void for_each_in_tile(const TileKey& tile, F&& f) const;
  /// Removes every cell of a tile (blocks left empty are freed; block indices change).
  void erase_tile(const TileKey& tile);

 private:
  TileKey tile_of_cell(const CellKey& k) const { return tiling_.tile_of_cell(k, voxel_size_); }
  void count_cell(std::uint32_t block_index, int c);

  double voxel_size_;
  Tiling tiling_;
  FlatIndex index_{512};  // 1024 slots to start
  std::vector<Block> blocks_;
  std::vector<TileKey> block_tile_;   ///< Tile of the block's first cell.
  std::vector<std::uint8_t> block_single_;  ///< 1 when the whole block lies in block_tile_.
  std::vector<NdtCell> pool_;
  std::vector<std::uint32_t> free_pool_;
  std::map<TileKey, std::size_t> tile_cells_;
};

template <class F>
void BlockMap::for_each_in_tile(const TileKey& tile, F&& f) const {
  for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
    const bool single = block_single_[b];
    if (single && block_tile_[b] != tile) continue;
    const Block& blk = blocks_[b];
    for (int c = 0; c < kBlockCells; ++c) {
      if (blk.stats[c] == kUntouched) continue;
      const CellKey key = cell_of_block(index_.key(b), c);
      if (!single && tile_of_cell(key) != tile) continue;
      f(key, blk.log_odds[c], blk.stats[c] == kNone ? nullptr : &pool_[blk.stats[c]]);
    }
  }
}

}  // namespace steadymap
