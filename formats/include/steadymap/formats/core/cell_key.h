#pragma once
// Integer keys of voxels (cells) and of submaps (tiles). Both are floor(position / size) per axis,
// so bounds are half-open [key·size, (key+1)·size) and every point has exactly one key.
#include <cmath>
#include <cstdint>
#include <functional>

#include <Eigen/Core>

namespace steadymap {

struct CellKey {
  std::int32_t x = 0, y = 0, z = 0;
  friend bool operator==(const CellKey& a, const CellKey& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const CellKey& a, const CellKey& b) { return !(a == b); }
  friend bool operator<(const CellKey& a, const CellKey& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
  }
};
using TileKey = CellKey;  ///< Same shape, different size: a submap index.

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    // Teschner et al. spatial hash; cheap and well spread for lattice keys.
    return (static_cast<std::size_t>(static_cast<std::uint32_t>(k.x)) * 73856093u) ^
           (static_cast<std::size_t>(static_cast<std::uint32_t>(k.y)) * 19349669u) ^
           (static_cast<std::size_t>(static_cast<std::uint32_t>(k.z)) * 83492791u);
  }
};

/// The voxel holding p (world frame, metres).
inline CellKey cell_key_of(const Eigen::Vector3d& p_world, double voxel_size) {
  return {static_cast<std::int32_t>(std::floor(p_world.x() / voxel_size)),
          static_cast<std::int32_t>(std::floor(p_world.y() / voxel_size)),
          static_cast<std::int32_t>(std::floor(p_world.z() / voxel_size))};
}
inline Eigen::Vector3d cell_center(const CellKey& k, double voxel_size) {
  return (Eigen::Vector3d(k.x, k.y, k.z) + Eigen::Vector3d::Constant(0.5)) * voxel_size;
}

/// Tiling of the world into equal submaps: tile = floor((p − origin) / size) per axis.
struct Tiling {
  Eigen::Vector3d size{200.0, 200.0, 20.0};    ///< Submap extent along x, y, z [m].
  Eigen::Vector3d origin{0.0, 0.0, -10.0};     ///< A corner of tile (0,0,0) [m, world frame].

  TileKey tile_of(const Eigen::Vector3d& p_world) const {
    const Eigen::Vector3d q = (p_world - origin).cwiseQuotient(size);
    return {static_cast<std::int32_t>(std::floor(q.x())), static_cast<std::int32_t>(std::floor(q.y())),
            static_cast<std::int32_t>(std::floor(q.z()))};
  }
  /// A cell belongs to the tile that holds its centre, so each cell is in exactly one submap.
  TileKey tile_of_cell(const CellKey& k, double voxel_size) const { return tile_of(cell_center(k, voxel_size)); }
  Eigen::Vector3d tile_min(const TileKey& t) const { return origin + Eigen::Vector3d(t.x, t.y, t.z).cwiseProduct(size); }
  Eigen::Vector3d tile_max(const TileKey& t) const { return tile_min(t) + size; }
};

}  // namespace steadymap
