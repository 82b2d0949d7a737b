#pragma once
// The map view's cells laid out for the scoring's lookups: bricks of 4 × 4 × 4 cells in a dense
// grid over the resident cells' extent, each brick a 64-bit occupancy mask and the offset of its
// Gaussians, which lie brick after brick (cells of a brick in bit order). A lookup is an index into
// the grid (a few hundred kilobytes, so it stays in cache where a hash table of every cell would
// not), a bit test and a population count; no probing. It returns the same Gaussian as
// the map view's hash table, so the scores do not depend on which of the two is asked.
#include <cstdint>
#include <utility>
#include <vector>

#include "steadymap/localizer/ndt_map_view.h"

namespace steadymap::internal {

/// Set bits of x (SWAR: the x86-64 baseline has no POPCNT instruction).
inline unsigned popcount64(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<unsigned>((x * 0x0101010101010101ull) >> 56);
}

class CellBricks {
 public:
  /// Grids larger than this many bricks are not built (dense() is then false): the hash table serves.
  static constexpr std::size_t kMaxGridBricks = std::size_t{1} << 22;

  /// Rebuilds from the cells: packed keys (pack_key) and their Gaussians, each key once.
  void build(const std::vector<std::pair<std::uint64_t, const MapGaussian*>>& cells);
  bool dense() const { return dense_; }

  /// The Gaussian of the cell with key k, given in the packed key's offset form u = k + kPackLimit
  /// per axis (0 ≤ u < 2²¹), or nullptr. Requires dense().
  const MapGaussian* find(std::int64_t ux, std::int64_t uy, std::int64_t uz) const {
    const auto bx = static_cast<std::uint64_t>((ux >> 2) - x0_), by = static_cast<std::uint64_t>((uy >> 2) - y0_),
               bz = static_cast<std::uint64_t>((uz >> 2) - z0_);
    if (bx >= nx_ || by >= ny_ || bz >= nz_) return nullptr;
    const Brick& brick = bricks_[grid_[(bz * ny_ + by) * nx_ + bx]];  // brick 0 is empty
    const std::uint64_t bit = std::uint64_t{1} << ((ux & 3) | ((uy & 3) << 2) | ((uz & 3) << 4));
    if (!(brick.mask & bit)) return nullptr;
    return &gaussians_[brick.offset + popcount64(brick.mask & (bit - 1))];
  }

 private:
  struct Brick {
    std::uint64_t mask = 0;
    std::uint32_t offset = 0;
  };
  bool dense_ = false;
  std::int64_t x0_ = 0, y0_ = 0, z0_ = 0;  ///< Brick coordinates of the grid's first brick
  std::uint64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> grid_;  ///< Brick index per grid position, 0 (an empty brick) where no cell is
  std::vector<Brick> bricks_;         ///< [0]: the empty brick
  std::vector<MapGaussian> gaussians_;
};

}  // namespace steadymap::internal
