// The caption strip: scale bar, words, legend, trajectory keys.
#include <cstdio>

#include "render_internal.h"

namespace steadymap::render {
namespace {

std::string length_label(double metres) {
  char buf[32];
  if (metres >= 1000.0) {
    std::snprintf(buf, sizeof buf, "%g km", metres / 1000.0);
  } else if (metres >= 1.0) {
    std::snprintf(buf, sizeof buf, "%g m", metres);
  } else {
    std::snprintf(buf, sizeof buf, "%g cm", metres * 100.0);
  }
  return buf;
}

// A swatch 7 font pixels high in line with the text; returns the x after it and a gap.
int draw_swatch(Image* image, int x, int y, int scale, const LegendEntry& e) {
  if (e.line) {
    image->fill_rect(x, y + 3 * scale, x + 14 * scale, y + 5 * scale, e.color);
    return x + 16 * scale;
  }
  image->fill_rect(x, y, x + 7 * scale, y + 7 * scale, kBlack);
  image->fill_rect(x + scale / 2 + 1, y + scale / 2 + 1, x + 7 * scale - scale / 2 - 1, y + 7 * scale - scale / 2 - 1, e.color);
  return x + 9 * scale;
}

// Scale bar of the largest nice length up to a third of the image width, with end ticks.
void draw_scale_bar(Image* image, int left, int y, int scale, double resolution) {
  const int max_px = std::max(20, image->width() / 3);
  const double metres = nice_length(max_px * resolution);
  const int length_px = std::max(1, static_cast<int>(metres / resolution + 0.5));
  image->fill_rect(left, y + 2 * scale, left + length_px, y + 5 * scale, kBlack);
  image->fill_rect(left, y, left + scale, y + 7 * scale, kBlack);
  image->fill_rect(left + length_px - scale, y, left + length_px, y + 7 * scale, kBlack);
  const int x = draw_text(image, left + length_px + 3 * scale, y, length_label(metres), kBlack, scale);
  draw_text(image, x + 3 * kGlyphAdvance * scale, y, "x up, y right (seen from above)", kBlack, scale);
}

}  // namespace

void draw_caption(Image* image, int left, int top, int scale, const Caption& caption) {
  const int line = kLineHeight * scale;
  int y = top + scale * 2;
  draw_scale_bar(image, left, y, scale, caption.resolution);
  for (const std::string& text : caption.text_lines) draw_text(image, left, y += line, text, kBlack, scale);
  y += line;
  int x = left;
  for (const LegendEntry& e : caption.legend) {
    x = draw_swatch(image, x, y, scale, e);
    x = draw_text(image, x, y, e.text, kBlack, scale) + 3 * kGlyphAdvance * scale / 2;
  }
  for (const LegendEntry& e : caption.trajectories) {
    y += line;
    draw_text(image, draw_swatch(image, left, y, scale, e), y, e.text, kBlack, scale);
  }
}

}  // namespace steadymap::render
