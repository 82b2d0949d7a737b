#pragma once
// CellKey packed into 63 bits (21 bits per axis, offset binary) for flat hash tables
// (flat_table.h), and the multiplicative hash used with them. Keys must satisfy |k| < 2^20 per
// axis (±629 km at 0.6 m); packable() tells.
#include <cstdint>

#include "steadymap/formats/core/cell_key.h"

namespace steadymap {

inline constexpr std::int32_t kPackLimit = 1 << 20;             ///< |key| per axis must be below this.
inline constexpr std::int32_t kMaxPackedKey = kPackLimit - 1;  ///< Largest |key| per axis.
inline constexpr std::uint64_t kEmptyPackedKey = ~std::uint64_t{0};  ///< Never a valid packed key.

/// True when every axis of k fits the 21-bit packing (±1,048,575 cells: ±629 km at 0.6 m).
inline bool packable(const CellKey& k) {
  return k.x >= -kMaxPackedKey && k.x <= kMaxPackedKey && k.y >= -kMaxPackedKey && k.y <= kMaxPackedKey &&
         k.z >= -kMaxPackedKey && k.z <= kMaxPackedKey;
}
/// 21 bits per axis; never equal to kEmptyPackedKey. Requires packable(k).
inline std::uint64_t pack_key(const CellKey& k) {
  constexpr std::int64_t off = std::int64_t{1} << 20;
  return (static_cast<std::uint64_t>(k.x + off) << 42) | (static_cast<std::uint64_t>(k.y + off) << 21) |
         static_cast<std::uint64_t>(k.z + off);
}
inline CellKey unpack_key(std::uint64_t p) {
  constexpr std::int64_t off = std::int64_t{1} << 20;
  constexpr std::uint64_t m = (std::uint64_t{1} << 21) - 1;
  return {static_cast<std::int32_t>(static_cast<std::int64_t>((p >> 42) & m) - off),
          static_cast<std::int32_t>(static_cast<std::int64_t>((p >> 21) & m) - off),
          static_cast<std::int32_t>(static_cast<std::int64_t>(p & m) - off)};
}
/// Fibonacci hashing: the top `bits` bits of key · 2^64/φ.
inline std::uint64_t hash_packed(std::uint64_t p, int bits) { return (p * 0x9E3779B97F4A7C15ull) >> (64 - bits); }

/// floor(x) for |x| < 2³¹ without a libm call (x86-64 has no SSE4.1 round by default).
inline std::int32_t fast_floor(double x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - static_cast<std::int32_t>(x < static_cast<double>(i));
}

}  // namespace steadymap
