// Velodyne .bin and raw .png: the 65 real scans, a synthetic .png written with libpng here (not by
// the library), .bin == convert(.png), and a corpus of broken files.
#include "steadymap/converters/velodyne.h"

#include <png.h>

#include <cmath>
#include <cstring>

#include "converters_test_util.h"
#include "steadymap/converters/traversal.h"

namespace steadymap {
namespace {

using test::robotcar_sample;

TEST(VelodyneBin, AllRealScansDecodeWithRingsFromTheTable) {
  const Traversal traversal(robotcar_sample());
  ASSERT_EQ(traversal.velodyne_stamps().size(), 65u);
  for (Timestamp stamp : traversal.velodyne_stamps()) {
    const VelodyneScan scan = read_velodyne_bin(traversal.scan_path_bin(stamp));
    ASSERT_GT(scan.size(), 15000u) << stamp;
    ASSERT_LT(scan.size(), 30000u) << stamp;
    EXPECT_EQ(scan.stamp_us, stamp);
    EXPECT_TRUE(scan.point_stamps_us.empty());
    EXPECT_EQ(scan.ring.front(), 0);
    EXPECT_EQ(scan.ring.back(), 31);
    double worst = 0;
    std::size_t descents = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const Eigen::Vector3d p = scan.points_sensor[i].cast<double>();
      const double el = std::atan2(p.z() + 0.090805, std::hypot(p.x(), p.y()));
      worst = std::max(worst, std::abs(el - kHdl32Elevations[scan.ring[i]]));
      if (i > 0 && scan.ring[i] < scan.ring[i - 1]) ++descents;
      ASSERT_GT(p.norm(), 0.9);
    }
    EXPECT_LT(worst, 1e-5) << stamp;  // CONVENTIONS §1.2
    EXPECT_EQ(descents, 0u) << "points are ring-major";
  }
}

TEST(VelodyneBin, SensorFrameIsZDown) {
  const Traversal traversal(robotcar_sample());
  const VelodyneScan scan = traversal.read_scan(traversal.velodyne_stamps().front());
  std::vector<float> z;  // the most downward-looking laser (31) sees the ground below the sensor
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.ring[i] == 31) z.push_back(scan.points_sensor[i].z());
  }
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  EXPECT_GT(z[z.size() / 2], 1.3f);
  EXPECT_LT(z[z.size() / 2], 2.5f);
}

TEST(VelodyneBin, EveryRealPointIsTheSdkConversionOfARawReturn) {
  const Traversal traversal(robotcar_sample());
  const VelodyneScan scan = traversal.read_scan(traversal.velodyne_stamps()[7]);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    Hdl32Return ret;
    ASSERT_TRUE(hdl32_return_of(scan.points_sensor[i], &ret)) << i;
    EXPECT_EQ(ret.laser, scan.ring[i]);
    const Eigen::Vector3f q =
        hdl32_point(ret.laser, ret.range_raw * kHdl32RangeResolution, ret.azimuth_raw * (2.0 * M_PI) / 36000.0);
    ASSERT_EQ(q, scan.points_sensor[i]) << "point " << i << " is not reproduced bit for bit";
  }
}

TEST(VelodyneConvert, KnownPoint) {
  // Laser 8 has elevation 0: range 10 m at azimuth 90° → x = 10, y = 0, z = −0.090805.
  const Eigen::Vector3f p = hdl32_point(8, 10.0, M_PI / 2);
  EXPECT_NEAR(p.x(), 10.0f, 1e-5f);
  EXPECT_NEAR(p.y(), 0.0f, 1e-5f);
  EXPECT_NEAR(p.z(), -0.090805f, 1e-6f);
  const Eigen::Vector3f q = hdl32_point(0, 5.0, 0.0);  // azimuth 0 → −y
  EXPECT_NEAR(q.y(), -5.0 * std::cos(-0.1862), 1e-5);
  EXPECT_NEAR(q.z(), 5.0 * std::sin(-0.1862) - 0.090805, 1e-5);
  EXPECT_EQ(hdl32_ring_of(p), 8);
  EXPECT_EQ(hdl32_ring_of(Eigen::Vector3f(10, 0, 0.01f)), -1);  // between lasers 8 and 9
}

// ---- a synthetic raw .png, written with libpng's simplified API directly ----

struct SyntheticRaw {
  std::size_t columns = 40;
  std::vector<std::uint8_t> image;  // 106 × columns, row-major
  std::uint16_t range(int k, std::size_t c) const {
    return static_cast<std::uint16_t>((c * 37 + k * 11) % 4 == 0 ? 0 : 400 + 97 * k + 13 * c);
  }
  std::uint8_t intensity(int k, std::size_t c) const { return static_cast<std::uint8_t>((k * 7 + c) % 256); }
  std::uint16_t azimuth(std::size_t c) const { return static_cast<std::uint16_t>((c * 887 + 35000) % 36000); }
  Timestamp stamp(std::size_t c) const { return 1547131046710002 + 46 * static_cast<Timestamp>(c); }
  SyntheticRaw() {
    image.assign(106 * columns, 0);
    auto px = [&](int row, std::size_t c) -> std::uint8_t& { return image[row * columns + c]; };
    for (std::size_t c = 0; c < columns; ++c) {
      for (int k = 0; k < 32; ++k) {
        px(k, c) = intensity(k, c);
        px(32 + 2 * k, c) = range(k, c) & 0xFF;
        px(33 + 2 * k, c) = range(k, c) >> 8;
      }
      px(96, c) = azimuth(c) & 0xFF;
      px(97, c) = azimuth(c) >> 8;
      for (int b = 0; b < 8; ++b)
        px(98 + b, c) = static_cast<std::uint8_t>(static_cast<std::uint64_t>(stamp(c)) >> (8 * b));
    }
  }
};

void write_grey_png(const std::string& path, const std::vector<std::uint8_t>& pixels, std::size_t w, std::size_t h,
                    bool sixteen_bit = false) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = sixteen_bit ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
  std::vector<std::uint16_t> wide(pixels.begin(), pixels.end());
  const void* data = sixteen_bit ? static_cast<const void*>(wide.data()) : static_cast<const void*>(pixels.data());
  ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, data, 0, nullptr)) << image.message;
}

TEST(VelodynePng, SyntheticRawScanConvertsLikeTheSdk) {
  const auto dir = test::scratch_dir("converters_velodyne_png_synthetic");
  const SyntheticRaw raw;
  const std::string path = (dir / "1547131046710002.png").string();
  write_grey_png(path, raw.image, raw.columns, 106);
  const VelodyneScan scan = read_velodyne_png(path);
  EXPECT_EQ(scan.stamp_us, 1547131046710002);
  std::size_t i = 0;
  for (int k = 0; k < 32; ++k) {  // expected order: ring-major, column order inside a ring
    for (std::size_t c = 0; c < raw.columns; ++c) {
      const double r = raw.range(k, c) * 0.002;
      if (!(r > 1.0)) continue;
      const double el = kHdl32Elevations[k], az = raw.azimuth(c) * (2.0 * M_PI) / 36000.0;
      const Eigen::Vector3f expected(static_cast<float>(std::sin(az) * std::cos(el) * r),
                                     static_cast<float>(-std::cos(az) * std::cos(el) * r),
                                     static_cast<float>(std::sin(el) * r - 0.090805));
      ASSERT_LT(i, scan.size());
      EXPECT_EQ(scan.points_sensor[i], expected) << "ring " << k << " column " << c;
      EXPECT_EQ(scan.ring[i], k);
      EXPECT_EQ(scan.intensity[i], static_cast<float>(raw.intensity(k, c)));
      EXPECT_EQ(scan.point_stamps_us[i], raw.stamp(c));
      ++i;
    }
  }
  EXPECT_EQ(i, scan.size());
  EXPECT_GT(i, 500u);
  EXPECT_LT(i, 32 * raw.columns);  // some ranges are 0 or ≤ 1 m
}

TEST(VelodynePng, BinEqualsConvertedPng) {
  const auto dir = test::scratch_dir("converters_velodyne_png_bin");
  const SyntheticRaw raw;
  write_grey_png((dir / "1.png").string(), raw.image, raw.columns, 106);
  const VelodyneScan from_png = read_velodyne_png((dir / "1.png").string());
  write_velodyne_bin((dir / "1.bin").string(), from_png);
  const VelodyneScan from_bin = read_velodyne_bin((dir / "1.bin").string());
  EXPECT_EQ(from_bin.points_sensor, from_png.points_sensor);
  EXPECT_EQ(from_bin.intensity, from_png.intensity);
  EXPECT_EQ(from_bin.ring, from_png.ring);
}

TEST(VelodynePng, RealScanThroughARawPngComesBackBitForBit) {
  // Each real point becomes one column holding only its laser's return; the conversion of that
  // .png must reproduce the .bin exactly (order, coordinates, intensities).
  const Traversal traversal(robotcar_sample());
  const VelodyneScan bin = traversal.read_scan(traversal.velodyne_stamps()[3]);
  VelodyneRaw raw;
  raw.resize(bin.size());
  for (std::size_t c = 0; c < bin.size(); ++c) {
    Hdl32Return ret;
    ASSERT_TRUE(hdl32_return_of(bin.points_sensor[c], &ret));
    raw.range[ret.laser * bin.size() + c] = ret.range_raw;
    raw.intensity[ret.laser * bin.size() + c] = static_cast<std::uint8_t>(bin.intensity[c]);
    raw.azimuth[c] = ret.azimuth_raw;
    raw.column_stamps_us[c] = bin.stamp_us + static_cast<Timestamp>(c);
  }
  const auto dir = test::scratch_dir("converters_velodyne_png_real");
  write_velodyne_raw_png((dir / "scan.png").string(), raw);
  const VelodyneScan png = read_velodyne_png((dir / "scan.png").string());
  EXPECT_EQ(png.points_sensor, bin.points_sensor);
  EXPECT_EQ(png.intensity, bin.intensity);
  EXPECT_EQ(png.ring, bin.ring);
}

TEST(VelodynePng, LibraryWriterRoundTrip) {
  const auto dir = test::scratch_dir("converters_velodyne_png_writer");
  const SyntheticRaw synthetic;
  write_grey_png((dir / "a.png").string(), synthetic.image, synthetic.columns, 106);
  const VelodyneRaw raw = read_velodyne_raw_png((dir / "a.png").string());
  write_velodyne_raw_png((dir / "b.png").string(), raw);
  const VelodyneRaw back = read_velodyne_raw_png((dir / "b.png").string());
  EXPECT_EQ(back.range, raw.range);
  EXPECT_EQ(back.intensity, raw.intensity);
  EXPECT_EQ(back.azimuth, raw.azimuth);
  EXPECT_EQ(back.column_stamps_us, raw.column_stamps_us);
  EXPECT_EQ(raw.column_stamps_us[5], synthetic.stamp(5));
  EXPECT_EQ(raw.range[3 * synthetic.columns + 7], synthetic.range(3, 7));
  EXPECT_TRUE(test::no_temporary_files(dir));
}

// ---- broken files ----

std::vector<char> planar_bin(const std::vector<std::array<float, 4>>& points) {
  const std::size_t n = points.size();
  std::vector<float> planar(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 4; ++c) planar[c * n + i] = points[i][c];
  }
  std::vector<char> bytes(planar.size() * 4);
  std::memcpy(bytes.data(), planar.data(), bytes.size());
  return bytes;
}

TEST(VelodyneBin, BrokenFiles) {
  const auto dir = test::scratch_dir("converters_velodyne_bin_bad");
  const Eigen::Vector3f good = hdl32_point(8, 10.0, 1.0);
  const std::array<float, 4> ok = {good.x(), good.y(), good.z(), 12.0f};
  const auto write = [&](const std::string& name, const std::vector<char>& bytes) {
    test::write_bytes(dir / name, bytes);
    return (dir / name).string();
  };
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("empty.bin", {})), "empty.bin", "expected 16·N bytes", "found 0 bytes");
  std::vector<char> truncated = planar_bin({ok, ok});
  truncated.resize(truncated.size() - 3);
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("truncated.bin", truncated)), "found 29 bytes");
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("nan.bin", planar_bin({ok, {good.x(), NAN, good.z(), 1}}))),
                     "byte offset 12 (point 1, y)", "expected a finite float32");
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("inf.bin", planar_bin({{INFINITY, 0, 0, 1}}))),
                     "byte offset 0 (point 0, x)", "finite");
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("intensity.bin", planar_bin({ok, {good.x(), good.y(), good.z(), 300}}))),
                     "point 1", "intensity in [0, 255], found 300");
  EXPECT_INPUT_ERROR(read_velodyne_bin(write("ring.bin", planar_bin({ok, {10, 0, 0.01f, 1}}))), "point 1",
                     "expected an HDL-32E elevation");
  EXPECT_INPUT_ERROR(read_velodyne_bin((dir / "missing.bin").string()), "missing.bin", "cannot open");
  EXPECT_EQ(read_velodyne_bin(write("1.bin", planar_bin({ok}))).size(), 1u);
}

TEST(VelodynePng, BrokenFiles) {
  const auto dir = test::scratch_dir("converters_velodyne_png_bad");
  const SyntheticRaw raw;
  const auto path = [&](const std::string& name) { return (dir / name).string(); };
  test::write_text(dir / "text.png", "not a png at all");
  EXPECT_INPUT_ERROR(read_velodyne_png(path("text.png")), "text.png", "PNG signature");
  write_grey_png(path("rows.png"), std::vector<std::uint8_t>(105 * 10, 1), 10, 105);
  EXPECT_INPUT_ERROR(read_velodyne_png(path("rows.png")), "106 rows",
                     "found 8-bit colour type 0, 105 rows × 10 columns");
  write_grey_png(path("wide.png"), raw.image, raw.columns, 106, true);
  EXPECT_INPUT_ERROR(read_velodyne_png(path("wide.png")), "found 16-bit");
  write_grey_png(path("good.png"), raw.image, raw.columns, 106);
  std::vector<char> bytes = test::read_bytes(path("good.png"));
  bytes.resize(bytes.size() / 2);
  test::write_bytes(path("truncated.png"), bytes);
  EXPECT_INPUT_ERROR(read_velodyne_png(path("truncated.png")), "truncated.png", "libpng");
  std::vector<std::uint8_t> image = raw.image;
  image[96 * raw.columns + 4] = 0xA0;  // 36000 = 0x8CA0
  image[97 * raw.columns + 4] = 0x8C;
  write_grey_png(path("azimuth.png"), image, raw.columns, 106);
  EXPECT_INPUT_ERROR(read_velodyne_png(path("azimuth.png")), "column 4, rows 96-97",
                     "azimuth below 36000 (× 0.01°), found 36000");
  image = raw.image;
  image[98 * raw.columns + 9] = 0;  // column 9 earlier than column 8
  write_grey_png(path("stamps.png"), image, raw.columns, 106);
  EXPECT_INPUT_ERROR(read_velodyne_png(path("stamps.png")), "column 9", "column time stamp");
  EXPECT_INPUT_ERROR(read_velodyne_png(path("none.png")), "none.png", "cannot open");
}

}  // namespace
}  // namespace steadymap
