#pragma once
// Private to the renderer: an RGB raster with the few drawing primitives a map picture needs, a
// built-in 5×7 bitmap font, the PNG writer (libpng) and the caption.
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "steadymap/formats/io/archive.h"
#include "steadymap/inspectors/render.h"
#include "steadymap/inspectors/render_palette.h"

namespace steadymap::render {

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};

/// 8-bit RGB, row-major, origin top-left. Drawing clips to the image.
class Image {
 public:
  Image(int width, int height, Rgb fill);
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& bytes() const { return rgb_; }
  Rgb get(int x, int y) const;
  void set(int x, int y, Rgb c);
  /// Fills [x0, x1) × [y0, y1).
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// A line of `thickness` pixels (square brush) from (x0, y0) to (x1, y1).
  void draw_line(int x0, int y0, int x1, int y1, Rgb c, int thickness);

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

/// Draws ASCII text (32–126; others as '?') with its top-left at (x, y), each font pixel a
/// scale × scale square; returns the x just after the text.
int draw_text(Image* image, int x, int y, const std::string& text, Rgb c, int scale);
int text_width(const std::string& text, int scale);
inline constexpr int kGlyphAdvance = 6;  ///< Font cell width (5 + 1 spacing) in font pixels.
inline constexpr int kLineHeight = 10;   ///< Caption line pitch in font pixels.

/// Writes the image as an 8-bit RGB PNG (libpng), atomically. InputError on failure.
void write_png(const Image& image, const std::string& path);

/// One legend entry: a coloured swatch (or a line sample) and its words.
struct LegendEntry {
  Rgb color;
  std::string text;
  bool line = false;  ///< Draw a line sample instead of a filled square.
};

/// What the caption says; it is drawn in the strip below the map, starting at row `top`.
struct Caption {
  double resolution = 1.0;           ///< [m / px], for the scale bar.
  std::vector<std::string> text_lines;  ///< Drawn after the scale-bar line.
  std::vector<LegendEntry> legend;   ///< One line of entries.
  std::vector<LegendEntry> trajectories;  ///< One line each.
};
void draw_caption(Image* image, int left, int top, int scale, const Caption& caption);

/// The scale-bar length: 1, 2 or 5 × 10^k metres, the largest not above `max_m` (≥ 1 mm).
double nice_length(double max_m);

// ---- Raster passes (render_raster.cc) ----

/// Whether a cell of the map is drawn (render.h: class colouring draws occupied cells with points).
bool drawn(const NdtCell& c, RenderColor color);

/// Cell-key bounds of what is drawn, and a histogram of the map's drawn z keys.
struct Extent {
  std::int64_t kx_min = std::numeric_limits<std::int64_t>::max(), kx_max = std::numeric_limits<std::int64_t>::min();
  std::int64_t ky_min = std::numeric_limits<std::int64_t>::max(), ky_max = std::numeric_limits<std::int64_t>::min();
  std::map<std::int32_t, std::uint64_t> z_keys;
  std::uint64_t cells = 0;  ///< Drawn cells of the map (not of the overlay).
  void add(const CellKey& k, bool count_height);
  bool empty() const { return kx_min > kx_max; }
};
/// Pass 1: the map's drawn cells and, if `other` is given, its occupied cells with points.
void scan_extent(const ArchiveReader& map, RenderColor color, const ArchiveReader* other, Extent* extent);
/// Heights (−z) at the 2nd and 98th percentile of the drawn cells' voxel centres [m].
std::pair<double, double> height_range(const Extent& extent, double voxel_size);

inline constexpr float kNoHeight = -std::numeric_limits<float>::infinity();
/// What one pixel's column holds.
struct Pixel {
  float top = kNoHeight;           ///< Highest drawn content [m above the world origin].
  float top_occupied = kNoHeight;  ///< Highest occupied content [m].
  float max_log_odds = kNoHeight;  ///< Highest log-odds in the column.
  std::int8_t top_class = -1;      ///< Dominant class of the highest drawn cell (−1: no points).
};

/// The map area: w × h pixels, row 0 at world x = x_max, column 0 at world y = y_min.
struct Canvas {
  int w = 0, h = 0;
  double res = 1.0, x_max = 0.0, y_min = 0.0;  ///< [m / px], [m], [m]
  std::vector<Pixel> px;
  std::vector<std::uint8_t> overlay;           ///< 1 where the diff map has a cell the map lacks.
  /// Pixels [c0, c1) × [r0, r1) whose centres lie in the voxel column of `k` (at least the one
  /// holding the voxel centre), clipped to the canvas.
  void footprint(const CellKey& k, double voxel_size, int* c0, int* c1, int* r0, int* r1) const;
};
/// Pass 2: accumulates every drawn cell into the pixels of its footprint.
void accumulate_map(const ArchiveReader& map, RenderColor color, Canvas* canvas, std::uint64_t* cells_drawn);
/// Pass 3: marks the occupied cells (with points) of `other` whose key `map` lacks.
void accumulate_overlay(const ArchiveReader& map, const ArchiveReader& other, Canvas* canvas, std::uint64_t* count);

}  // namespace steadymap::render
