// The one PNG encoder (png.h) through libpng's full API. libpng reports errors by longjmp: the
// setjmp function below constructs no C++ objects, and the row table is allocated before the jump
// point, so nothing is leaked or skipped.
#include <png.h>

#include <vector>

#include "steadymap/converters/png.h"
#include "png_errors.h"

namespace steadymap {
namespace {

using detail::on_png_error;
using detail::on_png_warning;
using detail::PngErrors;

bool write_rows(png_structp png, png_infop info, std::FILE* f, const PngPixels& image, const PngOptions& options,
                png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  if (options.compression_level >= 0) png_set_compression_level(png, options.compression_level);
  if (options.unfiltered) png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, image.width, image.height, 8, image.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (options.srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

bool encode_png(std::FILE* file, const PngPixels& image, const PngOptions& options, std::string* error) {
  const std::size_t stride = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels);
  std::vector<png_bytep> rows(image.height);
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = const_cast<png_bytep>(image.pixels + r * stride);
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = info && write_rows(png, info, file, image, options, rows.data());
  png_destroy_write_struct(&png, &info);
  if (!ok && error) *error = errors.message;
  return ok;
}

}  // namespace steadymap
