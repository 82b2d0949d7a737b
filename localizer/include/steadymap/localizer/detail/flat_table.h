#pragma once
// A flat open-addressing hash table keyed by packed cell keys (linear probing, power-of-two
// capacity, load ≤ 0.7). Keys and values sit side by side, so a hit costs one cache line in most
// cases. No erase: tables are rebuilt (map view) or cleared (scan builder).
#include <cstdint>
#include <vector>

#include "steadymap/formats/cell_key.h"

namespace steadymap::detail {

inline constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};
inline constexpr std::int32_t kPackLimit = 1 << 20;  ///< |key| per axis must be below this.

/// True when every axis of k fits the 21-bit packing (±1,048,575 cells: ±629 km at 0.6 m).
inline bool packable(const CellKey& k) {
  return k.x > -kPackLimit && k.x < kPackLimit && k.y > -kPackLimit && k.y < kPackLimit && k.z > -kPackLimit &&
         k.z < kPackLimit;
}
/// floor(x) for |x| < 2³¹ without a libm call (x86-64 has no SSE4.1 round by default).
inline std::int32_t fast_floor(double x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - static_cast<std::int32_t>(x < static_cast<double>(i));
}

/// 21 bits per axis; never equal to kEmptyKey. Requires packable(k).
inline std::uint64_t pack(const CellKey& k) {
  const auto u = [](std::int32_t v) { return static_cast<std::uint64_t>(v + kPackLimit) & 0x1FFFFFu; };
  return (u(k.x) << 42) | (u(k.y) << 21) | u(k.z);
}

template <typename Value>
class FlatTable {
 public:
  struct Slot {
    std::uint64_t key = kEmptyKey;
    Value value{};
  };

  explicit FlatTable(std::size_t expected = 0) { reset(expected); }

  /// Empties the table and sizes it for `expected` entries.
  void reset(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity * 7 < expected * 10) capacity *= 2;
    slots_.assign(capacity, Slot{});
    set_capacity(capacity);
    size_ = 0;
  }
  /// Mean number of slots a successful find() inspects (1 = no collision): a diagnostic of the hash.
  double mean_probe_length() const {
    std::size_t total = 0;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      if (slots_[i].key != kEmptyKey) total += ((i - index_of(slots_[i].key)) & mask_) + 1;
    }
    return size_ ? static_cast<double>(total) / static_cast<double>(size_) : 0.0;
  }
  std::size_t capacity() const { return slots_.size(); }
  /// Empties the table, keeping its capacity (cost proportional to the capacity).
  void clear() { reset_slots(); }
  std::size_t size() const { return size_; }

  const Value* find(std::uint64_t key) const {
    for (std::size_t i = index_of(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return &s.value;
      if (s.key == kEmptyKey) return nullptr;
    }
  }
  /// The value under key, inserted value-initialised if absent (*inserted tells which).
  Value* find_or_insert(std::uint64_t key, bool* inserted) {
    if ((size_ + 1) * 10 > slots_.size() * 7) grow();
    for (std::size_t i = index_of(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.key == key) {
        *inserted = false;
        return &s.value;
      }
      if (s.key == kEmptyKey) {
        s.key = key;
        ++size_;
        *inserted = true;
        return &s.value;
      }
    }
  }

 private:
  std::size_t index_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);  // Fibonacci hashing
  }
  void set_capacity(std::size_t capacity) {
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  void reset_slots() {
    for (Slot& s : slots_) s = Slot{};
    size_ = 0;
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, Slot{});
    set_capacity(slots_.size());
    for (const Slot& s : old) {
      if (s.key == kEmptyKey) continue;
      std::size_t i = index_of(s.key);
      while (slots_[i].key != kEmptyKey) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 60;
  std::size_t size_ = 0;
};

}  // namespace steadymap::detail
