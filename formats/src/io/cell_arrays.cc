#include "cell_arrays.h"

#include <algorithm>
#include <numeric>

namespace steadymap {

std::vector<std::size_t> key_order(const Submap& submap) {
  std::vector<std::size_t> order(submap.keys.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return submap.keys[a] < submap.keys[b]; });
  return order;
}

CellArrays to_cell_arrays(const Submap& submap, const std::vector<std::size_t>& order) {
  const std::size_t n = order.size();
  CellArrays a;
  a.cell_key.resize(3 * n), a.n.resize(n), a.mean_offset.resize(3 * n), a.scatter.resize(6 * n);
  a.log_odds.resize(n), a.class_points.resize(3 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const CellKey& k = submap.keys[order[j]];
    const NdtCell& c = submap.cells[order[j]];
    a.cell_key[3 * j] = k.x, a.cell_key[3 * j + 1] = k.y, a.cell_key[3 * j + 2] = k.z;
    a.n[j] = c.n;
    a.log_odds[j] = c.log_odds;
    for (int i = 0; i < 3; ++i) a.mean_offset[3 * j + i] = c.mean[i], a.class_points[3 * j + i] = c.class_points[i];
    for (int i = 0; i < 6; ++i) a.scatter[6 * j + i] = c.scatter[i];
  }
  return a;
}

Submap from_cell_arrays(const TileKey& key, const CellArrays& a) {
  const std::size_t n = a.rows();
  Submap s;
  s.key = key;
  s.keys.resize(n);
  s.cells.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    s.keys[j] = {a.cell_key[3 * j], a.cell_key[3 * j + 1], a.cell_key[3 * j + 2]};
    NdtCell& c = s.cells[j];
    c.n = a.n[j];
    c.log_odds = a.log_odds[j];
    for (int i = 0; i < 3; ++i) c.mean[i] = a.mean_offset[3 * j + i], c.class_points[i] = a.class_points[3 * j + i];
    for (int i = 0; i < 6; ++i) c.scatter[i] = a.scatter[6 * j + i];
  }
  return s;
}

}  // namespace steadymap
