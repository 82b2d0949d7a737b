#include "steadymap/simulator/writers.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "steadymap/converters/png.h"
#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/core/error.h"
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
    const Eigen::Vector3f p = hdl32_point(laser, r.range_raw * kHdl32RangeResolution, az);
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
  VelodyneRaw raw;
  raw.resize(cols);
  for (std::size_t c = 0; c < cols; ++c) {
    for (int k = 0; k < kHdl32Lasers; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) * cols + c;
      const SimReturn& r = scan.returns[i];
      raw.intensity[i] = r.range_raw ? r.intensity : 0;
      raw.range[i] = r.range_raw;
    }
    raw.azimuth[c] = scan.azimuth_raw[c];
    raw.column_stamps_us[c] = scan.column_stamps[c];
  }
  return velodyne_raw_image(raw);
}

void write_velodyne_png(const std::string& path, const SimScan& scan, int compression) {
  const std::vector<std::uint8_t> img = raw_image(scan);
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) fail(path, "cannot create file");
  PngOptions options;
  options.compression_level = compression;
  options.unfiltered = true;
  if (!encode_png(f.get(), {img.data(), static_cast<std::uint32_t>(scan.timing.columns), kHdl32PngRows, 1}, options)) {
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
