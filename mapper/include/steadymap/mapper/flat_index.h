#pragma once
// A scan-local open-addressing table: packed cell key → dense index 0, 1, 2, … in first-insertion
// order. clear() costs O(entries), so one table serves every scan without reallocating.
#include <cstdint>
#include <vector>

#include "steadymap/mapper/packed_key.h"

namespace steadymap {

class FlatIndex {
 public:
  explicit FlatIndex(int initial_bits = 12) { rehash(initial_bits); }

  /// Index of `key`, inserting it as size() when new; *inserted tells which.
  std::uint32_t find_or_insert(std::uint64_t key, bool* inserted) {
    if (2 * (keys_.size() + 1) > table_.size()) rehash(bits_ + 1);
    std::size_t i = hash_packed(key, bits_);
    for (;;) {
      Slot& s = table_[i];
      if (s.key == key) {
        *inserted = false;
        return s.index;
      }
      if (s.key == kEmptyPackedKey) {
        s.key = key;
        s.index = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        used_.push_back(static_cast<std::uint32_t>(i));
        *inserted = true;
        return s.index;
      }
      i = (i + 1) & mask_;
    }
  }
  static constexpr std::uint32_t kNotFound = ~std::uint32_t{0};
  /// Index of `key`, or kNotFound.
  std::uint32_t find(std::uint64_t key) const {
    std::size_t i = hash_packed(key, bits_);
    for (;;) {
      const Slot& s = table_[i];
      if (s.key == key) return s.index;
      if (s.key == kEmptyPackedKey) return kNotFound;
      i = (i + 1) & mask_;
    }
  }
  std::size_t size() const { return keys_.size(); }
  std::size_t memory_bytes() const { return table_.capacity() * sizeof(Slot) + keys_.capacity() * 8 + used_.capacity() * 4; }
  std::uint64_t key(std::uint32_t index) const { return keys_[index]; }
  const std::vector<std::uint64_t>& keys() const { return keys_; }
  void clear() {
    for (std::uint32_t i : used_) table_[i].key = kEmptyPackedKey;
    used_.clear();
    keys_.clear();
  }

 private:
  struct Slot {
    std::uint64_t key = kEmptyPackedKey;
    std::uint32_t index = 0;
  };
  void rehash(int bits) {
    bits_ = bits;
    table_.assign(std::size_t{1} << bits, Slot{});
    mask_ = table_.size() - 1;
    used_.clear();
    for (std::uint32_t idx = 0; idx < keys_.size(); ++idx) {
      std::size_t i = hash_packed(keys_[idx], bits_);
      while (table_[i].key != kEmptyPackedKey) i = (i + 1) & mask_;
      table_[i] = {keys_[idx], idx};
      used_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  int bits_ = 0;
  std::size_t mask_ = 0;
  std::vector<Slot> table_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> used_;
};

}  // namespace steadymap
