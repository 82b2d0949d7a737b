#include "steadymap/simulator/writers.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "steadymap/formats/error.h"
#include "steadymap/simulator/robotcar.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the RobotCar files are little-endian; this writer assumes an LE host");

namespace steadymap::sim {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(located(path, "", what + ": " + std::strerror(errno)));
}

// libpng error handler: report through the png struct's jump buffer.
void png_error_fn(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void png_warning_fn(png_structp, png_const_charp) {}

bool encode_png(std::FILE* f, const std::vector<std::uint8_t>& image, int cols, int compression) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(kHdl32PngRows);
  for (int r = 0; r < kHdl32PngRows; ++r) rows[r] = const_cast<png_bytep>(image.data() + static_cast<std::size_t>(r) * cols);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, compression);
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(cols), kHdl32PngRows, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_file(const std::string& path, const void* data, std::size_t size) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) fail(path, "cannot create file");
  if (size > 0 && std::fwrite(data, 1, size, f.get()) != size) fail(path, "write failed");
  if (std::fclose(f.release()) != 0) fail(path, "write failed");
}

std::vector<float> planar_points(const SimScan& scan, const std::vector<std::size_t>& order) {
  const std::size_t n = order.size(), cols = static_cast<std::size_t>(scan.timing.columns);
  std::vector<float> out(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t idx = order[i];
    const int laser = static_cast<int>(idx / cols);
    const SimReturn& r = scan.returns[idx];
    const double az = scan.azimuth_raw[idx % cols] * (2.0 * M_PI / kHdl32AzimuthUnits);
    const Eigen::Vector3f p = hdl32_point(laser, r.range_raw * kHdl32RangeUnit, az);
    out[i] = p.x();
    out[n + i] = p.y();
    out[2 * n + i] = p.z();
    out[3 * n + i] = static_cast<float>(r.intensity);
  }
  return out;
}

void write_velodyne_bin(const std::string& path, const SimScan& scan, const std::vector<std::size_t>& order) {
  const std::vector<float> planar = planar_points(scan, order);
  write_file(path, planar.data(), planar.size() * sizeof(float));
}

std::vector<std::uint8_t> raw_image(const SimScan& scan) {
  const std::size_t cols = static_cast<std::size_t>(scan.timing.columns);
  std::vector<std::uint8_t> img(kHdl32PngRows * cols, 0);
  auto px = [&](int row, std::size_t c) -> std::uint8_t& { return img[static_cast<std::size_t>(row) * cols + c]; };
  for (std::size_t c = 0; c < cols; ++c) {
    for (int k = 0; k < kHdl32Lasers; ++k) {
      const SimReturn& r = scan.returns[static_cast<std::size_t>(k) * cols + c];
      px(k, c) = r.range_raw ? r.intensity : 0;
      px(32 + 2 * k, c) = static_cast<std::uint8_t>(r.range_raw & 0xFF);
      px(33 + 2 * k, c) = static_cast<std::uint8_t>(r.range_raw >> 8);
    }
    px(96, c) = static_cast<std::uint8_t>(scan.azimuth_raw[c] & 0xFF);
    px(97, c) = static_cast<std::uint8_t>(scan.azimuth_raw[c] >> 8);
    const std::uint64_t t = static_cast<std::uint64_t>(scan.column_stamps[c]);
    for (int b = 0; b < 8; ++b) px(98 + b, c) = static_cast<std::uint8_t>(t >> (8 * b));
  }
  return img;
}

void write_velodyne_png(const std::string& path, const SimScan& scan, int compression) {
  const std::vector<std::uint8_t> img = raw_image(scan);
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) fail(path, "cannot create file");
  if (!encode_png(f.get(), img, scan.timing.columns, compression)) {
    throw InputError(located(path, "", "libpng could not encode the raw scan"));
  }
  if (std::fclose(f.release()) != 0) fail(path, "write failed");
}

void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels) {
  write_file(path, labels.data(), labels.size() * sizeof(std::uint32_t));
}

void write_truth(const std::string& path, const SimScan& scan, const std::vector<std::size_t>& order) {
  std::vector<std::uint8_t> bytes(3 * order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const SimReturn& r = scan.returns[order[i]];
    bytes[3 * i] = r.dynamic;
    bytes[3 * i + 1] = static_cast<std::uint8_t>(r.semantic & 0xFF);
    bytes[3 * i + 2] = static_cast<std::uint8_t>(r.semantic >> 8);
  }
  write_file(path, bytes.data(), bytes.size());
}

}  // namespace steadymap::sim
