#include "steadymap/ndt_om/block_map.h"

namespace steadymap {

std::uint32_t BlockMap::block(std::uint64_t b) {
  bool inserted = false;
  const std::uint32_t i = index_.find_or_insert(b, &inserted);
  if (inserted) {
    Block blk;
    blk.log_odds.fill(0.0f);
    blk.stats.fill(kUntouched);
    blocks_.push_back(blk);
    const TileKey first = tile_of_cell(cell_of_block(b, 0));
    block_tile_.push_back(first);
    block_single_.push_back(tile_of_cell(cell_of_block(b, kBlockCells - 1)) == first);
  }
  return i;
}

void BlockMap::count_cell(std::uint32_t block_index, int c) {
  const TileKey t = block_single_[block_index] ? block_tile_[block_index]
                                               : tile_of_cell(cell_of_block(index_.key(block_index), c));
  ++tile_cells_[t];
}

NdtCell& BlockMap::stats_of(std::uint32_t block_index, int c) {
  touch(block_index, c);
  std::uint32_t& s = blocks_[block_index].stats[c];
  if (s == kNone) {
    if (!free_pool_.empty()) {
      s = free_pool_.back();
      free_pool_.pop_back();
      pool_[s] = NdtCell{};
    } else {
      s = static_cast<std::uint32_t>(pool_.size());
      pool_.emplace_back();
    }
  }
  return pool_[s];
}

void BlockMap::release_stats(std::uint32_t block_index, int c) {
  std::uint32_t& s = blocks_[block_index].stats[c];
  if (s == kNone || s == kUntouched) return;
  free_pool_.push_back(s);
  s = kNone;
}

std::size_t BlockMap::cells() const {
  std::size_t n = 0;
  for (const auto& [tile, count] : tile_cells_) n += count;
  return n;
}

std::size_t BlockMap::memory_bytes() const {
  return index_.memory_bytes() + blocks_.capacity() * (sizeof(Block) + sizeof(TileKey) + 1) +
         pool_.capacity() * sizeof(NdtCell) + free_pool_.capacity() * sizeof(std::uint32_t);
}

void BlockMap::erase_tile(const TileKey& tile) {
  std::vector<std::uint64_t> kept_keys;
  std::size_t out = 0;
  for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
    Block& blk = blocks_[b];
    bool any_left = false;
    if (!block_single_[b] || block_tile_[b] == tile) {
      for (int c = 0; c < kBlockCells; ++c) {
        if (blk.stats[c] == kUntouched) continue;
        if (!block_single_[b] && tile_of_cell(cell_of_block(index_.key(b), c)) != tile) {
          any_left = true;
          continue;
        }
        release_stats(b, c);
        blk.stats[c] = kUntouched;
        blk.log_odds[c] = 0.0f;
      }
    } else {
      any_left = true;
    }
    if (!any_left) continue;
    kept_keys.push_back(index_.key(b));
    blocks_[out] = blk;
    block_tile_[out] = block_tile_[b];
    block_single_[out] = block_single_[b];
    ++out;
  }
  blocks_.resize(out);
  block_tile_.resize(out);
  block_single_.resize(out);
  index_.clear();
  bool inserted = false;
  for (std::uint64_t k : kept_keys) index_.find_or_insert(k, &inserted);
  tile_cells_.erase(tile);
  if (tile_cells_.empty()) {
    pool_.clear();
    free_pool_.clear();
  }
}

}  // namespace steadymap
