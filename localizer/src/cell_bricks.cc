#include "cell_bricks.h"

#include <algorithm>
#include <limits>

namespace steadymap::internal {

void CellBricks::build(const std::vector<std::pair<std::uint64_t, const MapGaussian*>>& cells) {
  constexpr std::uint64_t kAxis = (std::uint64_t{1} << 21) - 1;
  dense_ = false;
  grid_.clear();
  bricks_.clear();
  gaussians_.clear();
  nx_ = ny_ = nz_ = 0;
  bricks_.emplace_back();         // the empty brick
  if (cells.empty()) {
    nx_ = ny_ = nz_ = 1;          // one grid position, the empty brick: every lookup misses
    grid_.assign(1, 0);
    dense_ = true;
    return;
  }
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max(), kMin = std::numeric_limits<std::int64_t>::min();
  std::int64_t lo[3] = {kMax, kMax, kMax}, hi[3] = {kMin, kMin, kMin};
  for (const auto& [key, g] : cells) {
    const std::int64_t b[3] = {static_cast<std::int64_t>(key >> 42) >> 2, static_cast<std::int64_t>((key >> 21) & kAxis) >> 2,
                               static_cast<std::int64_t>(key & kAxis) >> 2};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b[a]), hi[a] = std::max(hi[a], b[a]);
  }
  const std::uint64_t n[3] = {static_cast<std::uint64_t>(hi[0] - lo[0] + 1), static_cast<std::uint64_t>(hi[1] - lo[1] + 1),
                              static_cast<std::uint64_t>(hi[2] - lo[2] + 1)};
  if (n[0] * n[1] > kMaxGridBricks || n[0] * n[1] * n[2] > kMaxGridBricks) return;  // the hash table serves
  x0_ = lo[0], y0_ = lo[1], z0_ = lo[2];
  nx_ = n[0], ny_ = n[1], nz_ = n[2];
  grid_.assign(nx_ * ny_ * nz_, 0);
  std::vector<std::pair<std::size_t, std::uint64_t>> place(cells.size());  // brick, bit of each cell
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::uint64_t key = cells[i].first;
    const std::int64_t ux = static_cast<std::int64_t>(key >> 42), uy = static_cast<std::int64_t>((key >> 21) & kAxis),
                       uz = static_cast<std::int64_t>(key & kAxis);
    const std::uint64_t at = ((static_cast<std::uint64_t>((uz >> 2) - z0_) * ny_) + static_cast<std::uint64_t>((uy >> 2) - y0_)) * nx_ +
                             static_cast<std::uint64_t>((ux >> 2) - x0_);
    if (grid_[at] == 0) {
      grid_[at] = static_cast<std::uint32_t>(bricks_.size());
      bricks_.emplace_back();
    }
    const auto b = static_cast<std::size_t>(grid_[at]);
    const std::uint64_t bit = std::uint64_t{1} << ((ux & 3) | ((uy & 3) << 2) | ((uz & 3) << 4));
    bricks_[b].mask |= bit;
    place[i] = {b, bit};
  }
  std::uint32_t offset = 0;
  for (std::size_t b = 1; b < bricks_.size(); ++b) {
    bricks_[b].offset = offset;
    offset += popcount64(bricks_[b].mask);
  }
  gaussians_.resize(offset);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Brick& b = bricks_[place[i].first];
    gaussians_[b.offset + popcount64(b.mask & (place[i].second - 1))] = *cells[i].second;
  }
  dense_ = true;
}

}  // namespace steadymap::internal
