#pragma once
// Velodyne HDL-32E scans of the Oxford Radar RobotCar logs (CONVENTIONS §1.2–1.3).
// Sensor frame: the SDK's, z DOWN (ground at z ≈ +1.5…+2.4 m), x/y from the azimuth as below.
//   .bin  little-endian float32, PLANAR 4×N: all x, all y, all z, all intensity; points ring by
//         ring (ring 0 = elevation −0.1862 first), azimuth order inside a ring; range > 1 m only.
//   .png  raw layout, 8-bit grey, 106 rows × N columns (one column per firing of the 32 lasers):
//         rows 0–31 intensity, 32–95 uint16 LE ranges (× 2 mm), 96–97 uint16 LE azimuth
//         (× 2π/36000 rad), 98–105 int64 LE column time stamp (µs).
// Conversion (SDK velodyne.py): z = sin(el)·r − 0.090805, x = sin(az)·cos(el)·r,
// y = −cos(az)·cos(el)·r; the .bin is exactly this conversion flattened ring-major.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "steadymap/converters/hdl32e.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {

/// Largest |elevation − table| (rad) accepted when recovering the ring of a .bin point; the real
/// scans match to 1e-5 rad, the table spacing is 0.023 rad.
constexpr double kRingTolerance = 2e-3;
/// Largest point count any scan reader accepts (.bin, .png columns × 32, KITTI .bin, .label); a
/// file claiming more is refused from its size before anything is allocated. A real HDL-32E scan
/// has ~25 k points.
constexpr std::size_t kMaxScanPoints = std::size_t{16} << 20;

/// One scan in the sensor frame (z down), points in file order.
struct VelodyneScan {
  Timestamp stamp_us = 0;                      ///< scan stamp: the file name (<stamp>.bin), 0 if not a number
  std::vector<Eigen::Vector3f> points_sensor;  ///< m, sensor frame (z down)
  std::vector<float> intensity;                ///< raw uint8 intensity as float
  std::vector<std::uint8_t> ring;              ///< laser index 0…31 (elevation table order)
  std::vector<Timestamp> point_stamps_us;      ///< per point (its column's stamp); empty for .bin
  std::size_t size() const { return points_sensor.size(); }
};

/// The raw .png content, laser-major: value of laser k in column c at [k * columns() + c].
struct VelodyneRaw {
  std::vector<std::uint8_t> intensity;      ///< 32 × N
  std::vector<std::uint16_t> range;         ///< 32 × N raw units (× kHdl32RangeResolution m), 0 = none
  std::vector<std::uint16_t> azimuth;       ///< N raw units (× kHdl32AzimuthResolution rad)
  std::vector<Timestamp> column_stamps_us;  ///< N, µs
  std::size_t columns() const { return azimuth.size(); }
  /// Allocates zeroed storage for n columns.
  void resize(std::size_t n);
};

/// Reads a planar float32 .bin. Throws InputError (file, byte offset, expected, found) on a size
/// that is not 16·N with N ≥ 1, a NaN/Inf value, an intensity outside [0, 255], or a point whose
/// elevation matches no laser within kRingTolerance.
VelodyneScan read_velodyne_bin(const std::string& path);
/// Writes points_sensor + intensity as a planar .bin, atomically.
void write_velodyne_bin(const std::string& path, const VelodyneScan& scan);

/// Reads the raw layout of a .png with libpng. Throws InputError on a file that is not an 8-bit
/// greyscale PNG with 106 rows and ≥ 1 column, or on a truncated/corrupt PNG.
VelodyneRaw read_velodyne_raw_png(const std::string& path);
/// The raw layout as 8-bit grey pixels, row-major (row r at [r · columns()]), kHdl32PngRows rows.
/// The sizes of `raw` must agree (as write_velodyne_raw_png checks).
std::vector<std::uint8_t> velodyne_raw_image(const VelodyneRaw& raw);
/// Writes the raw layout as an 8-bit greyscale .png (png.h, libpng's defaults), atomically.
void write_velodyne_raw_png(const std::string& path, const VelodyneRaw& raw);
/// read_velodyne_raw_png + hdl32_scan_from_raw; stamp_us from the file name.
VelodyneScan read_velodyne_png(const std::string& path);

/// The SDK conversion of a raw scan: ring-major, column order inside a ring, range > 1 m only,
/// per-point stamps from the columns; the result equals the .bin of the same scan. stamp_us = 0.
VelodyneScan hdl32_scan_from_raw(const VelodyneRaw& raw);
/// One return of laser `laser` at range_m and azimuth_rad → point in the sensor frame (z down),
/// computed in double like the SDK, rounded to float at the end.
Eigen::Vector3f hdl32_point(int laser, double range_m, double azimuth_rad);
/// A raw return: which laser fired, and the quantised range and azimuth.
struct Hdl32Return {
  int laser = 0;                  ///< 0…31
  std::uint16_t range_raw = 0;    ///< × kHdl32RangeResolution m
  std::uint16_t azimuth_raw = 0;  ///< × kHdl32AzimuthResolution rad, < 36000
};
/// Inverse of hdl32_point: the raw return that produces p_sensor (sensor frame, z down); false when
/// no laser matches the elevation or the range does not fit 16 bits. For every point of the real
/// .bin scans, hdl32_point(inverse) reproduces the point bit for bit.
bool hdl32_return_of(const Eigen::Vector3f& p_sensor, Hdl32Return* out);
/// Laser index whose elevation atan2(z + 0.090805, hypot(x, y)) is within `tolerance` (rad) of
/// p_sensor's, or -1. p_sensor in the sensor frame (z down).
int hdl32_ring_of(const Eigen::Vector3f& p_sensor, double tolerance = kRingTolerance);

/// The time stamp in a file name "<digits>.<ext>", or 0 when the stem is not a base-10 number.
Timestamp stamp_from_filename(const std::string& path);

}  // namespace steadymap
