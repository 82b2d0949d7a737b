#pragma once
// Internal: when a submap is final. Scan k can only touch cells within max_ray_length of its ray
// origin (the builder ignores farther points), so a tile whose box is farther than that from the
// origins of all scans after k is final once scan k is in; it can then be written and dropped.
#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/cell_key.h"

namespace steadymap::build {

class TileSchedule {
 public:
  /// origins[k] = ray origin of global scan k [m, world].
  TileSchedule(std::vector<Eigen::Vector3d> origins, const Tiling& tiling, double reach);
  /// Index of the last scan that can touch `tile` (computed on first request, then cached).
  std::uint64_t last_scan(const TileKey& tile);

 private:
  std::vector<Eigen::Vector3d> origins_;
  Tiling tiling_;
  double reach_;
  std::map<TileKey, std::uint64_t> cache_;
};

}  // namespace steadymap::build
