#pragma once
// The dynamic class of a lidar point (paper §IV): S static (unmovable), E semi-static (movable but
// not moving, e.g. a parked car), D dynamic (moving).
#include <cstdint>
#include <string>

namespace steadymap {

enum class DynamicClass : std::uint8_t { kStatic = 0, kSemiStatic = 1, kDynamic = 2 };
constexpr int kNumDynamicClasses = 3;

/// 'S', 'E' or 'D'.
char to_char(DynamicClass c);

/// A subset δ ⊆ {S, E, D}: which classes go into a map (δm) or into localisation (δz).
class ClassSet {
 public:
  constexpr ClassSet() = default;
  static constexpr ClassSet all() { return ClassSet(0b111); }
  static constexpr ClassSet static_only() { return ClassSet(0b001); }
  /// Parses "S,E,D", "S", "SE", "S,E" (case-insensitive); throws InputError naming the bad token.
  static ClassSet parse(const std::string& text);

  constexpr bool contains(DynamicClass c) const { return (bits_ >> static_cast<int>(c)) & 1u; }
  ClassSet& insert(DynamicClass c) {
    bits_ |= static_cast<std::uint8_t>(1u << static_cast<int>(c));
    return *this;
  }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr std::uint8_t bits() const { return bits_; }
  /// "S,E,D" order, e.g. "S" or "S,E".
  std::string to_string() const;
  friend constexpr bool operator==(ClassSet a, ClassSet b) { return a.bits_ == b.bits_; }
  friend constexpr bool operator!=(ClassSet a, ClassSet b) { return a.bits_ != b.bits_; }

 private:
  explicit constexpr ClassSet(std::uint8_t bits) : bits_(bits) {}
  std::uint8_t bits_ = 0;
};

}  // namespace steadymap
