#include "steadymap/pipeline/map_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/cell_key.h"

namespace steadymap {

double distance_to_nearest_cell(const ArchiveReader& reader, const Eigen::Vector2d& p) {
  std::vector<std::pair<double, TileKey>> boxes;  // (xy distance to the submap's bounds, its key)
  for (const SubmapInfo& s : reader.index()) {
    if (s.cell_count == 0) continue;
    const double dx = std::max({s.bounds_min.x() - p.x(), 0.0, p.x() - s.bounds_max.x()});
    const double dy = std::max({s.bounds_min.y() - p.y(), 0.0, p.y() - s.bounds_max.y()});
    boxes.emplace_back(std::hypot(dx, dy), s.key);
  }
  std::sort(boxes.begin(), boxes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const double voxel = reader.metadata().voxel_size;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [box_distance, key] : boxes) {
    if (box_distance > best) break;
    for (const CellKey& k : reader.load_submap(key).keys) {
      const Eigen::Vector3d c = cell_center(k, voxel);
      best = std::min(best, std::hypot(c.x() - p.x(), c.y() - p.y()));
    }
  }
  return best;
}

}  // namespace steadymap
