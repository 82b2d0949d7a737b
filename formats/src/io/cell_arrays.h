#pragma once
// A submap's cells as the six columns the archive stores (private to formats/): the one conversion
// between Submap and the datasets, and the digest over them.
#include <cstdint>
#include <vector>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

/// Row-major columns, one row per cell: what /submaps/a_b_c/<name> holds.
struct CellArrays {
  std::vector<std::int32_t> cell_key;        ///< [N, 3]
  std::vector<std::uint32_t> n;              ///< [N]
  std::vector<float> mean_offset;            ///< [N, 3]
  std::vector<float> scatter;                ///< [N, 6]
  std::vector<float> log_odds;               ///< [N]
  std::vector<std::uint32_t> class_points;   ///< [N, 3]
  std::size_t rows() const { return n.size(); }
};

/// The order that sorts a submap's cells by key.
std::vector<std::size_t> key_order(const Submap& submap);
/// The columns of submap's cells taken in `order`.
CellArrays to_cell_arrays(const Submap& submap, const std::vector<std::size_t>& order);
/// The cells of the columns, in row order.
Submap from_cell_arrays(const TileKey& key, const CellArrays& arrays);
/// FNV-1a 64 over the columns' little-endian bytes in declaration order (digest.h).
std::uint64_t cell_arrays_digest(const CellArrays& arrays);

}  // namespace steadymap
