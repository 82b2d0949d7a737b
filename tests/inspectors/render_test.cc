// steadymap render: the PNG is decoded with libpng and checked pixel by pixel on a known street.
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>

#include "io_test_maps.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/render.h"
#include "steadymap/inspectors/render_palette.h"
#include "test_util.h"

namespace steadymap {
namespace {

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Rgb at(int col, int row) const {
    const std::size_t i = (std::size_t(row) * width + col) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Decoded decode_png(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  Decoded d;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << "not a PNG: " << path << ": " << image.message;
    return d;
  }
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) ADD_FAILURE() << image.message;
  d.width = int(image.width), d.height = int(image.height);
  return d;
}

const Rgb kWhite{255, 255, 255};

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("render");
    street_ = testing::make_street_maps();
    testing::write_static_map(path("static.h5"), street_);
    testing::write_baseline_map(path("baseline.h5"), street_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// The pixel at the centre of cell column (kx, ky).
  static Rgb cell_pixel(const Decoded& png, const RenderResult& r, int kx, int ky) {
    int col = -1, row = -1;
    EXPECT_TRUE(r.pixel_of(cell_center({kx, ky, 0}, 0.6), &col, &row));
    return png.at(col, row);
  }
  std::filesystem::path dir_;
  testing::StreetMaps street_;
};

TEST_F(RenderTest, PngHasTheDocumentedSizeAndPixelsWhereCellsAre) {
  RenderConfig config;
  config.resolution = 0.6;
  const RenderResult r = render_map(path("static.h5"), path("static.png"), config);
  // x keys −20…19 (40 cells) and y keys 0…12 (13 cells) at one pixel per voxel.
  EXPECT_EQ(r.map_height_px, 40);
  EXPECT_EQ(r.map_width_px, 13);
  EXPECT_EQ(r.caption_height_px, 5 * 10 * 2 + 5 * 2);
  EXPECT_EQ(r.width, 800);  // min_width_px
  EXPECT_EQ(r.height, 12 + 40 + 12 + r.caption_height_px);
  EXPECT_EQ(r.cells_drawn, street_.static_keys.size() + street_.mixed_keys.size());
  const Decoded png = decode_png(path("static.png"));
  ASSERT_EQ(png.width, r.width);
  ASSERT_EQ(png.height, r.height);
  const Rgb ground = cell_pixel(png, r, 5, 3), wall = cell_pixel(png, r, 5, 12);
  EXPECT_NE(ground, kWhite);
  EXPECT_GT(ground.b, ground.r);  // Static: blue.
  EXPECT_LT(wall.r, ground.r);    // The wall is higher: deeper blue than the ground.
  EXPECT_EQ(cell_pixel(png, r, 5, 10), kWhite);  // Where the cars park in the baseline: nothing here.
  // The caption has dark text pixels below the map area.
  int dark = 0;
  for (int row = r.map_top_px + r.map_height_px + 12; row < r.height; ++row)
    for (int col = 0; col < r.width; ++col) dark += png.at(col, row).r < 64;
  EXPECT_GT(dark, 500);
}

TEST_F(RenderTest, ClassColoursAndTheDiffOverlay) {
  RenderConfig config;
  config.resolution = 0.6;
  const RenderResult base = render_map(path("baseline.h5"), path("baseline.png"), config);
  const Decoded png = decode_png(path("baseline.png"));
  const Rgb car = cell_pixel(png, base, street_.car_keys[0].x, street_.car_keys[0].y);
  EXPECT_GT(car.r, car.b);  // Semi-static: orange.
  config.diff_map = path("baseline.h5");
  const RenderResult r = render_map(path("static.h5"), path("overlay.png"), config);
  EXPECT_EQ(r.diff_cells_drawn, street_.car_keys.size());
  const Decoded overlay = decode_png(path("overlay.png"));
  for (const CellKey& k : street_.car_keys) EXPECT_EQ(cell_pixel(overlay, r, k.x, k.y), kOnlyInOtherColor);
  EXPECT_NE(cell_pixel(overlay, r, 5, 3), kOnlyInOtherColor);
}

TEST_F(RenderTest, OccupancyColoursAndTrajectories) {
  test::write_text(dir_ / "gt.tum", "100.0 -10.0 6.3 2.0 0 0 0 1\n101.0 10.0 6.3 2.0 0 0 0 1\n");
  RenderConfig config;
  config.resolution = 0.3;
  config.color = RenderColor::kOccupancy;
  config.trajectories = {(dir_ / "gt.tum").string()};
  const RenderResult r = render_map(path("static.h5"), path("occupancy.png"), config);
  EXPECT_EQ(r.map_height_px, 80);
  EXPECT_EQ(r.caption_height_px, 6 * 10 * 2 + 5 * 2);
  const Decoded png = decode_png(path("occupancy.png"));
  ASSERT_EQ(png.height, r.height);
  const Rgb ground = cell_pixel(png, r, 5, 3);
  EXPECT_GT(ground.r, ground.b);  // Occupied: yellow to red.
  int col = 0, row = 0;
  ASSERT_TRUE(r.pixel_of({0.1, 6.3, 0.0}, &col, &row));
  EXPECT_EQ(png.at(col, row), (Rgb{0, 150, 0}));  // The first trajectory is green.
}

TEST_F(RenderTest, RefusesPicturesOverThePixelLimit) {
  RenderConfig config;
  config.resolution = 0.01;
  config.max_pixels = 1000000;
  try {
    render_map(path("static.h5"), path("huge.png"), config);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pass a larger --resolution"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path("huge.png")));
}

}  // namespace
}  // namespace steadymap
