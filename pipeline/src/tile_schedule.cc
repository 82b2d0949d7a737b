#include "tile_schedule.h"

namespace steadymap::build {

TileSchedule::TileSchedule(std::vector<Eigen::Vector3d> origins, const Tiling& tiling, double reach)
    : origins_(std::move(origins)), tiling_(tiling), reach_(reach) {}

std::uint64_t TileSchedule::last_scan(const TileKey& tile) {
  auto it = cache_.find(tile);
  if (it != cache_.end()) return it->second;
  const Eigen::Vector3d lo = tiling_.tile_min(tile), hi = tiling_.tile_max(tile);
  const double reach2 = reach_ * reach_;
  std::uint64_t last = 0;
  for (std::size_t k = origins_.size(); k-- > 0;) {
    const Eigen::Vector3d d = (lo - origins_[k]).cwiseMax(origins_[k] - hi).cwiseMax(0.0);  // point-to-box
    if (d.squaredNorm() <= reach2) {
      last = k;
      break;
    }
  }
  cache_.emplace(tile, last);
  return last;
}

}  // namespace steadymap::build
