// The exact merge of maps, one tile at a time (map_merge.h).
#include "steadymap/ndt_om/map_merge.h"

#include <algorithm>
#include <tuple>

namespace steadymap {

void fuse_cell(NdtCell* cell, const NdtCell& other, const NdtOmConfig& config) {
  const float log_odds = cell->log_odds;
  merge_cells(cell, other);  // statistics and class counts; the log-odds is redone in double below
  cell->log_odds = clamp_log_odds(static_cast<double>(log_odds) + static_cast<double>(other.log_odds), config.occupancy);
  // Fusing a free cell (no points: the other map's rays crossed it) is a free-space update, after
  // which the builder drops the statistics of a cell at log-odds <= 0; fusing points is a hit,
  // after which it does not (a builder's map holds such cells: hits after carving).
  if (other.n == 0 && cell->n > 0 && drops_statistics(cell->log_odds, config)) {
    const float kept = cell->log_odds;
    *cell = NdtCell{};
    cell->log_odds = kept;
  }
}

Submap merge_submaps(const TileKey& tile, const std::vector<Submap>& parts, const NdtOmConfig& config) {
  // (key, part, index) sorted by key then part: the cells of one key in input order.
  std::vector<std::tuple<CellKey, std::size_t, std::size_t>> order;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (std::size_t i = 0; i < parts[p].keys.size(); ++i) order.emplace_back(parts[p].keys[i], p, i);
  }
  std::sort(order.begin(), order.end());
  Submap out;
  out.key = tile;
  for (std::size_t i = 0; i < order.size();) {
    const CellKey key = std::get<0>(order[i]);
    NdtCell cell = parts[std::get<1>(order[i])].cells[std::get<2>(order[i])];
    for (++i; i < order.size() && std::get<0>(order[i]) == key; ++i) {
      fuse_cell(&cell, parts[std::get<1>(order[i])].cells[std::get<2>(order[i])], config);
    }
    if (cell.n == 0 && !config.export_free_cells) continue;
    out.keys.push_back(key);
    out.cells.push_back(cell);
  }
  return out;
}

}  // namespace steadymap
