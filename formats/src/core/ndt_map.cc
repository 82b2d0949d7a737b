#include "steadymap/formats/core/ndt_map.h"

#include <algorithm>
#include <numeric>
#include <optional>

namespace steadymap {

void NdtMap::normalize() {
  std::sort(submaps.begin(), submaps.end(), [](const Submap& a, const Submap& b) { return a.key < b.key; });
  for (Submap& s : submaps) {
    std::vector<std::size_t> order(s.keys.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.keys[a] < s.keys[b]; });
    Submap sorted{s.key, {}, {}};
    sorted.keys.reserve(order.size());
    sorted.cells.reserve(order.size());
    for (std::size_t i : order) sorted.keys.push_back(s.keys[i]), sorted.cells.push_back(s.cells[i]);
    s = std::move(sorted);
  }
}

std::vector<SubmapInfo> NdtMap::index() const {
  std::vector<SubmapInfo> out;
  out.reserve(submaps.size());
  for (const Submap& s : submaps) {
    out.push_back({s.key, metadata.tiling.tile_min(s.key), metadata.tiling.tile_max(s.key), s.cells.size(), std::nullopt});
  }
  std::sort(out.begin(), out.end(), [](const SubmapInfo& a, const SubmapInfo& b) { return a.key < b.key; });
  return out;
}

const Submap* NdtMap::find(const TileKey& key) const {
  for (const Submap& s : submaps) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

std::uint64_t NdtMap::total_cells() const {
  std::uint64_t n = 0;
  for (const Submap& s : submaps) n += s.cells.size();
  return n;
}

}  // namespace steadymap
