// The raw RobotCar Velodyne .png layout (106 rows × N columns, 8-bit grey): decoded here through
// libpng, encoded through png.h. libpng reports errors by longjmp: the setjmp functions below
// construct no C++ objects, and all buffers are allocated before the jump point, so nothing is
// leaked or skipped.
#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "steadymap/converters/png.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "png_errors.h"

namespace steadymap {
namespace {

using detail::on_png_error;
using detail::on_png_warning;
using detail::PngErrors;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStruct() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

constexpr png_uint_32 kMaxColumns = 1000000;  ///< far above a full turn (~2200 firings)

/// Phase 1: signature and header. Returns false on a libpng error (message in errors).
bool read_header(png_structp png, png_infop info, std::FILE* f, png_uint_32* w, png_uint_32* h, int* depth, int* type) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_info(png, info);
  int interlace = 0, compression = 0, filter = 0;
  png_get_IHDR(png, info, w, h, depth, type, &interlace, &compression, &filter);
  return true;
}

/// Phase 2: the pixels into preallocated rows.
bool read_pixels(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

/// Decodes an 8-bit grey image of 106 rows; returns the pixels row-major and the column count.
std::vector<std::uint8_t> decode_png(const std::string& path, std::size_t* columns) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(located(path, "", std::string("cannot open Velodyne .png scan: ") + std::strerror(errno)));
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw InputError(located(path, "byte offset 0", "expected the PNG signature, found other bytes"));
  }
  PngErrors errors;
  ReadStruct state;
  state.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_png_error, on_png_warning);
  state.info = state.png ? png_create_info_struct(state.png) : nullptr;
  if (!state.info) throw InputError(located(path, "", "libpng could not allocate its state"));
  png_structp png = state.png;
  png_infop info = state.info;
  png_set_sig_bytes(png, 8);
  png_uint_32 w = 0, h = 0;
  int depth = 0, type = 0;
  if (!read_header(png, info, f.get(), &w, &h, &depth, &type))
    throw InputError(located(path, "PNG header", "libpng: " + errors.message));
  if (depth != 8 || type != PNG_COLOR_TYPE_GRAY || h != kHdl32PngRows || w == 0 || w > kMaxColumns ||
      png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
    throw InputError(
        located(path, "PNG header",
                "expected an 8-bit greyscale, non-interlaced image of 106 rows × N columns (1 ≤ N ≤ 1000000), found " +
                    std::to_string(depth) + "-bit colour type " + std::to_string(type) + ", " + std::to_string(h) +
                    " rows × " + std::to_string(w) + " columns"));
  }
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 r = 0; r < h; ++r) rows[r] = pixels.data() + static_cast<std::size_t>(r) * w;
  if (!read_pixels(png, info, rows.data()))
    throw InputError(located(path, "PNG image data", "libpng: " + errors.message));
  *columns = w;
  return pixels;
}

}  // namespace

void VelodyneRaw::resize(std::size_t n) {
  intensity.assign(32 * n, 0);
  range.assign(32 * n, 0);
  azimuth.assign(n, 0);
  column_stamps_us.assign(n, 0);
}

VelodyneRaw read_velodyne_raw_png(const std::string& path) {
  std::size_t n = 0;
  const std::vector<std::uint8_t> img = decode_png(path, &n);
  const auto px = [&](int row, std::size_t c) { return static_cast<std::uint32_t>(img[row * n + c]); };
  VelodyneRaw raw;
  raw.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    for (int k = 0; k < 32; ++k) {
      raw.intensity[k * n + c] = static_cast<std::uint8_t>(px(k, c));
      raw.range[k * n + c] = static_cast<std::uint16_t>(px(32 + 2 * k, c) | px(33 + 2 * k, c) << 8);
    }
    raw.azimuth[c] = static_cast<std::uint16_t>(px(96, c) | px(97, c) << 8);
    std::uint64_t stamp = 0;
    for (int b = 0; b < 8; ++b) stamp |= static_cast<std::uint64_t>(px(98 + b, c)) << (8 * b);
    raw.column_stamps_us[c] = static_cast<Timestamp>(stamp);
    const std::string where = "column " + std::to_string(c);
    if (raw.azimuth[c] >= 36000) {
      throw InputError(located(path, where + ", rows 96-97",
                               "expected an azimuth below 36000 (× 0.01°), found " + std::to_string(raw.azimuth[c])));
    }
    if (c > 0 && raw.column_stamps_us[c] < raw.column_stamps_us[c - 1]) {
      throw InputError(located(path, where + ", rows 98-105",
                               "expected a column time stamp ≥ " + std::to_string(raw.column_stamps_us[c - 1]) +
                                   ", found " + std::to_string(raw.column_stamps_us[c])));
    }
  }
  return raw;
}

std::vector<std::uint8_t> velodyne_raw_image(const VelodyneRaw& raw) {
  const std::size_t n = raw.columns();
  std::vector<std::uint8_t> img(kHdl32PngRows * n);
  for (std::size_t c = 0; c < n; ++c) {
    for (int k = 0; k < 32; ++k) {
      img[k * n + c] = raw.intensity[k * n + c];
      img[(32 + 2 * k) * n + c] = static_cast<std::uint8_t>(raw.range[k * n + c] & 0xFF);
      img[(33 + 2 * k) * n + c] = static_cast<std::uint8_t>(raw.range[k * n + c] >> 8);
    }
    img[96 * n + c] = static_cast<std::uint8_t>(raw.azimuth[c] & 0xFF);
    img[97 * n + c] = static_cast<std::uint8_t>(raw.azimuth[c] >> 8);
    const auto stamp = static_cast<std::uint64_t>(raw.column_stamps_us[c]);
    for (int b = 0; b < 8; ++b) img[(98 + b) * n + c] = static_cast<std::uint8_t>(stamp >> (8 * b));
  }
  return img;
}

void write_velodyne_raw_png(const std::string& path, const VelodyneRaw& raw) {
  const std::size_t n = raw.columns();
  if (n == 0 || raw.intensity.size() != 32 * n || raw.range.size() != 32 * n || raw.column_stamps_us.size() != n) {
    throw InputError(located(path, "", "expected a raw scan with 32 × N intensities and ranges and N stamps, N ≥ 1"));
  }
  const std::vector<std::uint8_t> img = velodyne_raw_image(raw);
  const PngPixels pixels{img.data(), static_cast<std::uint32_t>(n), kHdl32PngRows, 1};
  write_atomically(path, [&](const std::string& tmp) {
    File f(std::fopen(tmp.c_str(), "wb"));
    if (!f) throw InputError(located(path, "", std::string("cannot create output file: ") + std::strerror(errno)));
    std::string error;
    if (!encode_png(f.get(), pixels, PngOptions{}, &error) || std::fflush(f.get()) != 0)
      throw InputError(located(path, "", "cannot write the PNG: " + error));
  });
}

}  // namespace steadymap
