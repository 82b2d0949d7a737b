#pragma once
// The acceleration structure of the ray caster: a uniform 2D grid over frame L whose cells list
// the primitives whose footprint box overlaps them (compressed rows). A ray walks the cells its
// horizontal projection crosses (Amanatides–Woo), tests each primitive once (a per-thread mailbox)
// and stops as soon as the next cell starts beyond the nearest hit found. Each cell knows the top
// of its contents, so rays passing above a cell skip it and rays rising above everything stop.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "steadymap/simulator/primitives.h"

namespace steadymap::sim {

/// Per-thread scratch of SceneGrid::cast (the mailbox). Not shared between threads.
struct CastScratch {
  std::vector<std::uint32_t> stamp;
  std::uint32_t counter = 0;
};

class SceneGrid {
 public:
  SceneGrid() = default;
  /// Builds the grid over the primitives' footprints (frame L), cells of cell_size metres.
  SceneGrid(std::vector<Primitive> primitives, double cell_size);

  const std::vector<Primitive>& primitives() const { return primitives_; }
  /// Nearest hit of the ray (frame L) within (0, t_max); false if none.
  bool cast(const Ray& ray, double t_max, std::uint64_t ray_key, CastScratch& scratch, RayHit* hit) const;

 private:
  std::vector<Primitive> primitives_;
  Eigen::Vector2d min_{0.0, 0.0};
  double cell_ = 2.0;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> cell_start_;  ///< cols·rows + 1 offsets into ids_
  std::vector<std::uint32_t> ids_;
  std::vector<float> cell_top_;  ///< lowest z_top (the highest point, z down) of each cell's primitives
  double top_ = 0.0;             ///< lowest z_top of all primitives
};

}  // namespace steadymap::sim
