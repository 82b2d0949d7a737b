#pragma once
// The one PNG encoder (libpng): 8-bit grey or RGB rows into an open file. The callers keep their
// own file handling (atomic or plain) and messages; the options reproduce each caller's bytes:
//   raw Velodyne .png (velodyne.h)       grey, libpng's defaults
//   simulated Velodyne .png (simulator)  grey, zlib level 1, no row filters (fast)
//   render (inspectors)                  RGB with an sRGB chunk, as libpng's simplified writer does
#include <cstdint>
#include <cstdio>
#include <string>

namespace steadymap {

/// 8-bit pixels, row-major and packed: row r starts at pixels + r · width · channels.
struct PngPixels {
  const std::uint8_t* pixels = nullptr;
  std::uint32_t width = 0;   ///< columns, ≥ 1
  std::uint32_t height = 0;  ///< rows, ≥ 1
  int channels = 1;          ///< 1: grey, 3: RGB
};

struct PngOptions {
  int compression_level = -1;  ///< zlib level 0–9; -1 keeps libpng's default
  bool unfiltered = false;     ///< true: no row filters (faster to write); false: libpng's adaptive choice
  bool srgb = false;           ///< writes an sRGB chunk (perceptual intent)
};

/// Encodes `image` into `file` (opened for writing, left open, not flushed). Returns false when
/// libpng fails (bad size, write error), with libpng's message in *error when error is not null;
/// the file then holds part of a PNG.
bool encode_png(std::FILE* file, const PngPixels& image, const PngOptions& options = {}, std::string* error = nullptr);

}  // namespace steadymap
