// The raster, its primitives and the PNG writer (libpng's simplified API: no setjmp).
#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "render_internal.h"
#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/error.h"

namespace steadymap::render {

Image::Image(int width, int height, Rgb fill) : width_(width), height_(height), rgb_(std::size_t(width) * height * 3) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3) rgb_[i] = fill.r, rgb_[i + 1] = fill.g, rgb_[i + 2] = fill.b;
}

Rgb Image::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return {};
  const std::size_t i = (std::size_t(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = (std::size_t(y) * width_ + x) * 3;
  rgb_[i] = c.r, rgb_[i + 1] = c.g, rgb_[i + 2] = c.b;
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, c);
}

void Image::draw_line(int x0, int y0, int x1, int y1, Rgb c, int thickness) {
  // Bresenham with a square brush centred on each step.
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  const int lo = thickness / 2, hi = thickness - lo;
  for (int err = dx + dy;;) {
    fill_rect(x0 - lo, y0 - lo, x0 + hi, y0 + hi, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void write_png(const Image& image, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width());
    png.height = static_cast<png_uint_32>(image.height());
    png.format = PNG_FORMAT_RGB;
    errno = 0;
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.bytes().data(), image.width() * 3, nullptr)) {
      const std::string why = std::string(png.message) + " (" + system_reason("libpng gave no reason") + ")";
      png_image_free(&png);
      throw InputError(located(path, "", "cannot write PNG: " + why));
    }
  });
}

double nice_length(double max_m) {
  double step = 0.001;
  double best = step;
  for (int k = 0; k < 12; ++k, step *= 10.0) {
    for (const double f : {1.0, 2.0, 5.0}) {
      if (f * step <= max_m) best = f * step;
    }
  }
  return best;
}

}  // namespace steadymap::render
