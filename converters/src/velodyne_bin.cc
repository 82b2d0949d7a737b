// Velodyne .bin (planar float32 4×N) reading and writing, ring recovery from the elevation.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "steadymap/converters/velodyne.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "text_reader.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the RobotCar binary layouts are little-endian");

namespace steadymap {
namespace {

std::string offset(std::size_t byte) { return "byte offset " + std::to_string(byte); }

/// Checks every value and decodes one point; `n` points per plane.
void decode_point(const std::string& path, const std::vector<char>& bytes, std::size_t n, std::size_t i,
                  VelodyneScan* scan) {
  static const char* kPlane[4] = {"x", "y", "z", "intensity"};
  float v[4];
  for (std::size_t plane = 0; plane < 4; ++plane) {
    const std::size_t at = (plane * n + i) * sizeof(float);
    std::memcpy(&v[plane], bytes.data() + at, sizeof(float));
    if (!std::isfinite(v[plane])) {
      throw InputError(located(path, offset(at) + " (point " + std::to_string(i) + ", " + kPlane[plane] + ")",
                               "expected a finite float32, found " + std::to_string(v[plane])));
    }
  }
  if (v[3] < 0.0f || v[3] > 255.0f) {
    throw InputError(located(path, offset((3 * n + i) * sizeof(float)) + " (point " + std::to_string(i) + ")",
                             "expected an intensity in [0, 255], found " + std::to_string(v[3])));
  }
  const Eigen::Vector3f p(v[0], v[1], v[2]);
  const int ring = hdl32_ring_of(p);
  if (ring < 0) {
    const double el = std::atan2(static_cast<double>(p.z()) + kHdl32BaseToFire, std::hypot(p.x(), p.y()));
    throw InputError(located(path, offset(i * sizeof(float)) + " (point " + std::to_string(i) + ")",
                             "expected an HDL-32E elevation within " + std::to_string(kRingTolerance) +
                                 " rad of the laser table, found " + std::to_string(el) + " rad"));
  }
  scan->points_sensor.push_back(p);
  scan->intensity.push_back(v[3]);
  scan->ring.push_back(static_cast<std::uint8_t>(ring));
}

}  // namespace

int hdl32_ring_of(const Eigen::Vector3f& p_sensor, double tolerance) {
  // x² + y² of float coordinates is exact in double, so the root differs from std::hypot by at
  // most one rounding; hypot's overflow care costs as much as the rest of the point's decoding.
  const double x = p_sensor.x(), y = p_sensor.y();
  const double horizontal = std::sqrt(x * x + y * y), height = static_cast<double>(p_sensor.z()) + kHdl32BaseToFire;
  if (tolerance == kRingTolerance && horizontal > 0.0) {
    // |atan(t) − e_k| ≤ tol  ⇔  tan(e_k − tol) ≤ t ≤ tan(e_k + tol), t = height / horizontal: the
    // same test without an atan2 per point (a tenth of a scan's preparation). The table ascends in
    // steps of ≥ 0.0232 rad, so the intervals are disjoint and sorted.
    struct Bounds {
      std::array<double, kHdl32Lasers> lo, hi;
    };
    static const Bounds bounds = [] {
      Bounds b;
      for (int k = 0; k < kHdl32Lasers; ++k) {
        b.lo[k] = std::tan(kHdl32Elevations[k] - kRingTolerance);
        b.hi[k] = std::tan(kHdl32Elevations[k] + kRingTolerance);
      }
      return b;
    }();
    const double t = height / horizontal;
    const auto k = std::lower_bound(bounds.hi.begin(), bounds.hi.end(), t) - bounds.hi.begin();
    return k < kHdl32Lasers && t >= bounds.lo[k] ? static_cast<int>(k) : -1;
  }
  const double el = std::atan2(height, horizontal);
  int best = -1;
  double best_err = tolerance;
  for (int k = 0; k < kHdl32Lasers; ++k) {
    const double err = std::abs(el - kHdl32Elevations[k]);
    if (err <= best_err) {
      best = k;
      best_err = err;
    }
  }
  return best;
}

Timestamp stamp_from_filename(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  stem = stem.substr(0, stem.find('.'));
  if (stem.empty() || stem.size() > 18) return 0;
  Timestamp t = 0;
  for (char c : stem) {
    if (c < '0' || c > '9') return 0;
    t = t * 10 + (c - '0');
  }
  return t;
}

VelodyneScan read_velodyne_bin(const std::string& path) {
  const std::vector<char> bytes = detail::read_file_bytes(path, "Velodyne .bin scan", 16 * kMaxScanPoints);
  if (bytes.empty() || bytes.size() % 16 != 0) {
    throw InputError(located(path, "file size",
                             "expected 16·N bytes with N ≥ 1 (planar float32 x, y, z, intensity), found " +
                                 std::to_string(bytes.size()) + " bytes"));
  }
  const std::size_t n = bytes.size() / 16;
  VelodyneScan scan;
  scan.stamp_us = stamp_from_filename(path);
  scan.points_sensor.reserve(n);
  scan.intensity.reserve(n);
  scan.ring.reserve(n);
  for (std::size_t i = 0; i < n; ++i) decode_point(path, bytes, n, i, &scan);
  return scan;
}

void write_velodyne_bin(const std::string& path, const VelodyneScan& scan) {
  const std::size_t n = scan.size();
  if (scan.intensity.size() != n) {
    throw InputError(located(path, "",
                             "expected one intensity per point, found " + std::to_string(scan.intensity.size()) +
                                 " for " + std::to_string(n) + " points"));
  }
  std::vector<float> planar(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) planar[c * n + i] = scan.points_sensor[i][c];
    planar[3 * n + i] = scan.intensity[i];
  }
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(planar.data()),
              static_cast<std::streamsize>(planar.size() * sizeof(float)));
    if (!out.flush()) throw InputError(located(path, "", "write failed"));
  });
}

}  // namespace steadymap
