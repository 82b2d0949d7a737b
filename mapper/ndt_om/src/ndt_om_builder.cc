#include "steadymap/ndt_om/ndt_om_builder.h"

#include <algorithm>

#include "ndt_om_internal.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {

std::string NdtOmConfig::validate() const {
  if (std::string e = MapParameters::validate(); !e.empty()) return e;
  if (num_threads < 1 || num_threads > 256) return "num_threads must be in [1, 256]";
  return "";
}

NdtOmBuilder::NdtOmBuilder(const NdtOmConfig& config) {
  const std::string error = config.validate();
  if (!error.empty()) throw InputError("mapper config: " + error);
  impl_ = std::make_unique<Impl>(config);
  // Rays split into two half-spaces (see ndt_om_carve.cc): at most two traversal threads.
  impl_->workers.resize(config.num_threads > 1 ? 2 : 1);
  if (config.num_threads > 1) impl_->arena = std::make_unique<tbb::task_arena>(2);
}

NdtOmBuilder::~NdtOmBuilder() = default;
NdtOmBuilder::NdtOmBuilder(NdtOmBuilder&&) noexcept = default;
NdtOmBuilder& NdtOmBuilder::operator=(NdtOmBuilder&&) noexcept = default;

const NdtOmConfig& NdtOmBuilder::config() const { return impl_->config; }
const BuilderCounters& NdtOmBuilder::counters() const { return impl_->counters; }

std::optional<CellState> NdtOmBuilder::cell(const CellKey& key) const {
  if (!packable(key)) return std::nullopt;
  const BlockMap& map = impl_->map;
  const std::uint32_t b = map.find_block(block_key_of(key));
  if (b == BlockMap::kNone) return std::nullopt;
  const int c = cell_in_block(key);
  const BlockMap::Block& blk = map.at(b);
  if (blk.stats[c] == BlockMap::kUntouched) return std::nullopt;
  CellState state;
  state.log_odds = blk.log_odds[c];
  if (blk.stats[c] != BlockMap::kNone) {
    state.stats = map.pool(blk.stats[c]);
    state.stats->log_odds = blk.log_odds[c];
  }
  return state;
}

std::vector<TileKey> NdtOmBuilder::tiles() const {
  std::vector<TileKey> out;
  for (const auto& [tile, count] : impl_->map.tile_cells()) out.push_back(tile);
  return out;
}

std::size_t NdtOmBuilder::cells_in_memory() const { return impl_->map.cells(); }

std::size_t NdtOmBuilder::memory_bytes() const {
  std::size_t n = impl_->map.memory_bytes();
  for (const CarveWorker& w : impl_->workers) n += w.blocks.capacity() * sizeof(LocalBlock) + w.index.memory_bytes();
  return n + impl_->scan_cells.capacity() * sizeof(ScanCell) + impl_->rays.capacity() * sizeof(Ray);
}

namespace {

Submap export_tile(const BlockMap& map, const TileKey& tile, bool with_free_cells) {
  std::vector<std::pair<CellKey, NdtCell>> cells;
  map.for_each_in_tile(tile, [&](const CellKey& key, float log_odds, const NdtCell* stats) {
    if (!stats && !with_free_cells) return;
    NdtCell c = stats ? *stats : NdtCell{};
    c.log_odds = log_odds;
    cells.emplace_back(key, c);
  });
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Submap s;
  s.key = tile;
  s.keys.reserve(cells.size());
  s.cells.reserve(cells.size());
  for (const auto& [k, c] : cells) {
    s.keys.push_back(k);
    s.cells.push_back(c);
  }
  return s;
}

}  // namespace

Submap NdtOmBuilder::take_submap(const TileKey& tile) {
  Submap s = export_tile(impl_->map, tile, impl_->config.export_free_cells);
  impl_->map.erase_tile(tile);
  return s;
}

Submap NdtOmBuilder::snapshot_submap(const TileKey& tile) const { return export_tile(impl_->map, tile, true); }

void NdtOmBuilder::restore(const std::vector<Submap>& submaps, const BuilderCounters& counters) {
  const NdtOmConfig& config = impl_->config;
  impl_->map = BlockMap(config.voxel_size, config.tiling);
  BlockMap& map = impl_->map;
  for (const Submap& s : submaps) {
    if (s.keys.size() != s.cells.size()) throw InputError("checkpoint: submap " + submap_group_name(s.key) + " keys and cells differ in count");
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      if (!packable(s.keys[i]) || config.tiling.tile_of_cell(s.keys[i], config.voxel_size) != s.key) {
        throw InputError("checkpoint: cell (" + submap_group_name(s.keys[i]) + ") does not belong to submap " +
                         submap_group_name(s.key));
      }
      const std::uint32_t b = map.block(block_key_of(s.keys[i]));
      const int c = cell_in_block(s.keys[i]);
      map.touch(b, c);
      map.at(b).log_odds[c] = s.cells[i].log_odds;
      if (s.cells[i].n > 0) map.stats_of(b, c) = s.cells[i];
    }
  }
  impl_->counters = counters;
}

}  // namespace steadymap
