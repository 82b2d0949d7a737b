#pragma once
// Colours shared by `render` (PNG) and the point-cloud exports (PLY/PCD), so a cell looks the same
// in every viewer. The paper draws static content blue and removed content red; red is kept here
// for "only in the other map" (diff overlays), so semi-static is orange.
#include <array>
#include <cstdint>

#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& c) { return a.r == c.r && a.g == c.g && a.b == c.b; }
  friend bool operator!=(const Rgb& a, const Rgb& c) { return !(a == c); }
};

inline constexpr Rgb kStaticColor{50, 100, 210};       ///< S: blue.
inline constexpr Rgb kSemiStaticColor{240, 140, 20};   ///< E: orange.
inline constexpr Rgb kDynamicColor{170, 50, 200};      ///< D: purple.
inline constexpr Rgb kNoClassColor{150, 150, 150};     ///< A cell without points (free space): grey.
inline constexpr Rgb kOnlyInOtherColor{225, 0, 0};     ///< Diff: cell only in the second map (B / OTHER): red.
inline constexpr Rgb kOnlyInFirstColor{0, 170, 230};   ///< Diff: cell only in the first map (A): cyan.
inline constexpr Rgb kChangedColor{250, 210, 0};       ///< Diff: cell in both maps with different content: yellow.

/// The class with most points in the cell (ties: the lower of S < E < D), or −1 without points.
inline int dominant_class(const std::array<std::uint32_t, 3>& class_points) {
  int best = -1;
  std::uint32_t most = 0;
  for (int k = 0; k < 3; ++k) {
    if (class_points[k] > most) most = class_points[k], best = k;
  }
  return best;
}

/// Colour of a dominant class as returned by dominant_class (−1: kNoClassColor).
inline Rgb class_color(int dominant) {
  switch (dominant) {
    case 0: return kStaticColor;
    case 1: return kSemiStaticColor;
    case 2: return kDynamicColor;
    default: return kNoClassColor;
  }
}

}  // namespace steadymap
