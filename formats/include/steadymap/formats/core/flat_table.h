#pragma once
// Flat open-addressing hash tables keyed by packed cell keys (packed_key.h): linear probing,
// power-of-two capacity, load ≤ 0.7, Fibonacci hashing. No erase: tables are rebuilt or cleared.
//  - FlatTable<Value>: key → value, side by side, so a hit costs one cache line in most cases
//    (the localizer's map view and scan builder).
//  - FlatIndex: key → dense index 0, 1, 2, … in first-insertion order, with the keys in that
//    order (the mapper's block map, scan cells and clustering grids). Lookups never depend on
//    the table's layout, so results do not either.
#include <cstdint>
#include <vector>

#include "steadymap/formats/core/packed_key.h"

namespace steadymap {

template <typename Value>
class FlatTable {
 public:
  struct Slot {
    std::uint64_t key = kEmptyPackedKey;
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
  std::size_t capacity() const { return slots_.size(); }
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }
  /// Empties the table, keeping its capacity (cost proportional to the capacity).
  void clear() { reset_slots(); }
  std::size_t size() const { return size_; }

  const Value* find(std::uint64_t key) const {
    for (std::size_t i = index_of(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return &s.value;
      if (s.key == kEmptyPackedKey) return nullptr;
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
      if (s.key == kEmptyPackedKey) {
        s.key = key;
        ++size_;
        *inserted = true;
        return &s.value;
      }
    }
  }

 private:
  std::size_t index_of(std::uint64_t key) const { return static_cast<std::size_t>(hash_packed(key, bits_)); }
  void set_capacity(std::size_t capacity) {
    mask_ = capacity - 1;
    bits_ = 0;
    for (std::size_t c = capacity; c > 1; c >>= 1) ++bits_;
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
      if (s.key == kEmptyPackedKey) continue;
      std::size_t i = index_of(s.key);
      while (slots_[i].key != kEmptyPackedKey) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int bits_ = 4;
  std::size_t size_ = 0;
};

class FlatIndex {
 public:
  static constexpr std::uint32_t kNotFound = ~std::uint32_t{0};

  /// Sized for `expected` entries; it grows as needed.
  explicit FlatIndex(std::size_t expected = 2048) : table_(expected) {}

  /// Index of `key`, inserting it as size() when new; *inserted tells which.
  std::uint32_t find_or_insert(std::uint64_t key, bool* inserted) {
    std::uint32_t* index = table_.find_or_insert(key, inserted);
    if (*inserted) {
      *index = static_cast<std::uint32_t>(keys_.size());
      keys_.push_back(key);
    }
    return *index;
  }
  /// Index of `key`, or kNotFound.
  std::uint32_t find(std::uint64_t key) const {
    const std::uint32_t* index = table_.find(key);
    return index ? *index : kNotFound;
  }
  std::size_t size() const { return keys_.size(); }
  std::size_t memory_bytes() const { return table_.memory_bytes() + keys_.capacity() * sizeof(std::uint64_t); }
  /// The key of an index, and all keys in index (first-insertion) order.
  std::uint64_t key(std::uint32_t index) const { return keys_[index]; }
  const std::vector<std::uint64_t>& keys() const { return keys_; }
  /// Empties the index, keeping its capacity.
  void clear() {
    table_.clear();
    keys_.clear();
  }

 private:
  FlatTable<std::uint32_t> table_;
  std::vector<std::uint64_t> keys_;
};

}  // namespace steadymap
