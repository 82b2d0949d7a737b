// The raster, its primitives and the PNG writer (converters/png.h).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "render_internal.h"
#include "steadymap/converters/png.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"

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

namespace {

// What libpng's png_image_write_to_file does (the bytes too: RGB with an sRGB chunk): false with
// the reason in *why (libpng's message, or strerror of the failed open / flush / close), errno kept.
bool write_png_file(const Image& image, const std::string& file, std::string* why) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) {
    *why = std::strerror(errno);
    return false;
  }
  PngOptions options;
  options.srgb = true;
  const PngPixels pixels{image.bytes().data(), static_cast<std::uint32_t>(image.width()),
                         static_cast<std::uint32_t>(image.height()), 3};
  if (!encode_png(f, pixels, options, why)) {
    std::fclose(f);
    std::remove(file.c_str());
    return false;
  }
  int error = 0;
  if (std::fflush(f) == 0 && std::ferror(f) == 0) {
    if (std::fclose(f) == 0) return true;
    error = errno;
  } else {
    error = errno;
    std::fclose(f);
  }
  std::remove(file.c_str());
  errno = error;
  *why = std::strerror(error);
  return false;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) {
    errno = 0;
    std::string why;
    if (!write_png_file(image, tmp, &why)) {
      throw InputError(located(path, "", "cannot write PNG: " + why + " (" + system_reason("libpng gave no reason") + ")"));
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
