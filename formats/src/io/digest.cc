#include "steadymap/formats/io/digest.h"

#include <cstdio>
#include <cstring>
#include <string>

#include "cell_arrays.h"

namespace steadymap {
namespace {

/// Hashes the values of v as little-endian bytes, whatever the host's byte order.
template <typename T>
std::uint64_t hash_little_endian(const std::vector<T>& v, std::uint64_t hash) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  return fnv1a64(v.data(), v.size() * sizeof(T), hash);
#else
  for (const T& value : v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (std::size_t i = sizeof(T); i-- > 0;) hash = fnv1a64(&bytes[i], 1, hash);
  }
  return hash;
#endif
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= kFnv1a64Prime;
  }
  return hash;
}

std::uint64_t cell_arrays_digest(const CellArrays& a) {
  std::uint64_t h = kFnv1a64Offset;
  h = hash_little_endian(a.cell_key, h);
  h = hash_little_endian(a.n, h);
  h = hash_little_endian(a.mean_offset, h);
  h = hash_little_endian(a.scatter, h);
  h = hash_little_endian(a.log_odds, h);
  return hash_little_endian(a.class_points, h);
}

std::uint64_t submap_digest(const Submap& submap) { return cell_arrays_digest(to_cell_arrays(submap, key_order(submap))); }

std::string digest_hex(std::uint64_t digest) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(digest));
  return buf;
}

}  // namespace steadymap
