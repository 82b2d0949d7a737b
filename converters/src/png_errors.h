#pragma once
// libpng's error and warning callbacks for the converters' PNG units (png_write.cc,
// velodyne_png.cc): an error keeps libpng's message and longjmps back to the caller's setjmp.
#include <png.h>

#include <string>

namespace steadymap::detail {

/// Passed to png_create_*_struct as the error pointer.
struct PngErrors {
  std::string message;
};

inline void on_png_error(png_structp png, png_const_charp message) {
  static_cast<PngErrors*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}
inline void on_png_warning(png_structp, png_const_charp) {}

}  // namespace steadymap::detail
