#pragma once
// Content digests of archive data (format 2, formats/SCHEMA.md "Digest"): 64-bit FNV-1a
// (Fowler–Noll–Vo, variant 1a: for each byte, hash ^= byte, then hash *= prime), over the bytes as
// the file stores them (little-endian). Not a cryptographic hash: it detects damage, not forgery.
#include <cstddef>
#include <cstdint>
#include <string>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;  ///< FNV-1a 64 offset basis.
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ull;        ///< FNV-1a 64 prime.

/// Continues an FNV-1a 64 hash over `size` bytes; start with kFnv1a64Offset.
/// Reference vectors: "" → 0xcbf29ce484222325, "a" → 0xaf63dc4c8601ec8c, "foobar" → 0x85944171f73967e8.
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash = kFnv1a64Offset);

/// The digest format 2 keeps per submap in /index/digest: FNV-1a 64 over the little-endian bytes of
/// the submap's six cell datasets, cells sorted by key (as written), one dataset after the other in
/// the order cell_key, n, mean_offset, scatter, log_odds, class_points. `submap` need not be sorted.
std::uint64_t submap_digest(const Submap& submap);

/// "0x" and 16 lower-case hex digits, the way messages show digests.
std::string digest_hex(std::uint64_t digest);

}  // namespace steadymap
