// NdtMapView on the toy archive (40 m submaps): lazy loading around a box, the cache bound,
// seamless lookups across submap borders, the occupancy rule and the coarse level.
#include <gtest/gtest.h>

#include "steadymap/localizer/ndt_map_view.h"
#include "toy_scenario.h"

namespace steadymap {
namespace {

Eigen::AlignedBox2d point_box(double x, double y) { return Eigen::AlignedBox2d(Eigen::Vector2d(x, y), Eigen::Vector2d(x, y)); }

TEST(NdtMapView, LoadsOnlySubmapsNearTheBox) {
  MapViewConfig config;
  config.load_radius = 5.0;
  NdtMapView view(test::toy_scenario().archive, config);
  EXPECT_EQ(view.submap_reads(), 0u);
  EXPECT_EQ(view.resident_cells(), 0u);
  view.prepare(point_box(20.0, 20.0));  // 20 m from every border of tile (0, 0)
  EXPECT_EQ(view.resident_tiles(), (std::vector<TileKey>{{0, 0, 0}}));
  view.prepare(point_box(20.0, 20.0));
  EXPECT_EQ(view.submap_reads(), 1u);  // already resident: not read again
  view.prepare(point_box(37.0, 20.0));  // 3 m from tile (1, 0)
  EXPECT_EQ(view.resident_tiles(), (std::vector<TileKey>{{0, 0, 0}, {1, 0, 0}}));
  EXPECT_EQ(view.submap_reads(), 2u);
  const MapPrepareStats far = view.prepare(point_box(5000.0, 5000.0));
  EXPECT_EQ(far.wanted, 0u);
  EXPECT_EQ(far.loaded, 0u);
}

TEST(NdtMapView, KeepsAtMostTheConfiguredNumberOfSubmaps) {
  MapViewConfig config;
  config.load_radius = 0.0;
  config.max_cached_submaps = 2;
  NdtMapView view(test::toy_scenario().archive, config);
  view.prepare(point_box(20.0, 20.0));
  view.prepare(point_box(60.0, 20.0));
  const MapPrepareStats third = view.prepare(point_box(60.0, 60.0));
  EXPECT_EQ(third.evicted, 1u);
  EXPECT_EQ(view.resident_tiles(), (std::vector<TileKey>{{1, 0, 0}, {1, 1, 0}}));  // (0, 0) was least recent
  config.load_radius = 200.0;
  NdtMapView wide(test::toy_scenario().archive, config);
  const MapPrepareStats all = wide.prepare(point_box(20.0, 20.0));
  EXPECT_TRUE(all.truncated);
  EXPECT_GT(all.wanted, 2u);
  EXPECT_EQ(wide.resident_tiles().size(), 2u);
  const auto kept = wide.resident_tiles();
  EXPECT_NE(std::find(kept.begin(), kept.end(), TileKey{0, 0, 0}), kept.end());  // the nearest is kept
}

TEST(NdtMapView, LookupsAgreeWithTheArchiveEverywhere) {
  const std::string& path = test::toy_scenario().archive;
  MapViewConfig config;
  config.load_radius = 1000.0;
  NdtMapView view(path, config);
  view.prepare(point_box(40.0, 40.0));
  const ArchiveReader reader(path);
  std::size_t occupied = 0, free = 0;
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      Eigen::Vector3d mean;
      Eigen::Matrix3d cov;
      const bool usable = s.cells[i].log_odds > 0.0f && cell_gaussian(s.cells[i], reader.metadata().gaussian, &mean, &cov);
      const MapGaussian* g = view.find(s.keys[i]);
      if (!usable) {
        EXPECT_EQ(g, nullptr);
        free += s.cells[i].log_odds <= 0.0f;
        continue;
      }
      ++occupied;
      ASSERT_NE(g, nullptr);
      EXPECT_NEAR(g->mean[0], mean.x(), 1e-6);
      EXPECT_NEAR(g->cov[3], cov(1, 1), 1e-6);
      // By world position: the mean lies in its own cell, whichever submap holds it.
      const Eigen::Vector3d mw = s.cells[i].mean_world(s.keys[i], reader.metadata().voxel_size);
      EXPECT_EQ(view.find(mw), g) << "cell " << s.keys[i].x << " " << s.keys[i].y << " " << s.keys[i].z;
    }
  }
  EXPECT_EQ(view.resident_cells(), occupied);
  EXPECT_EQ(free, 20u);  // the ghost wall of write_toy_archive
  EXPECT_GT(occupied, 10000u);
}

TEST(NdtMapView, WallAcrossASubmapBorderIsFoundOnBothSides) {
  // Wall points within 1 m either side of the border x = 40 between tiles (0, ·) and (1, ·).
  MapViewConfig config;
  config.load_radius = 1000.0;
  NdtMapView view(test::toy_scenario().archive, config);
  view.prepare(point_box(40.0, 40.0));
  std::size_t left = 0, right = 0;
  for (const test::Wall& w : test::toy_scenario().world.walls) {
    for (double f = 0.0; f <= 1.0; f += 0.01) {
      const Eigen::Vector2d p = w.a + f * (w.b - w.a);
      if (std::abs(p.x() - 40.0) > 1.0) continue;
      const bool found = view.find(Eigen::Vector3d(p.x(), p.y(), -5.0)) != nullptr;
      (p.x() < 40.0 ? left : right) += found;
    }
  }
  EXPECT_GT(left, 0u);
  EXPECT_GT(right, 0u);
}

TEST(NdtMapView, CoarseCellsMergeTheirFineCellsExactly) {
  const std::string& path = test::toy_scenario().archive;
  MapViewConfig config;
  config.load_radius = 1000.0;
  NdtMapView view(path, config);
  view.prepare(point_box(40.0, 40.0));
  ASSERT_DOUBLE_EQ(view.coarse_voxel_size(), 2.4);
  EXPECT_GT(view.resident_coarse_cells(), 0u);
  // Recompute the coarse cell of the first occupied fine cell from all of the archive's fine cells.
  const ArchiveReader reader(path);
  CellKey fine_key;
  std::uint32_t fine_n = 0;
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size() && fine_n == 0; ++i) {
      if (s.cells[i].log_odds > 0.0f) fine_key = s.keys[i], fine_n = s.cells[i].n;
    }
    if (fine_n > 0) break;
  }
  ASSERT_GT(fine_n, 0u);
  const CellKey coarse_key = cell_key_of(cell_center(fine_key, 0.6), 2.4);
  NdtCell merged;
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      const Eigen::Vector3d m = s.cells[i].mean_world(s.keys[i], 0.6);
      if (s.cells[i].log_odds <= 0.0f || cell_key_of(cell_center(s.keys[i], 0.6), 2.4) != coarse_key) continue;
      merge_statistics(&merged, s.cells[i].n, m - cell_center(coarse_key, 2.4), s.cells[i].scatter_matrix());
    }
  }
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  const MapGaussian* g = view.find_coarse(coarse_key);
  ASSERT_TRUE(cell_gaussian(merged, reader.metadata().gaussian, &mean, &cov));
  ASSERT_NE(g, nullptr);
  EXPECT_GT(merged.n, fine_n);
  EXPECT_NEAR(g->mean[0], mean.x(), 1e-4);
  EXPECT_NEAR(g->mean[1], mean.y(), 1e-4);
  EXPECT_NEAR(g->cov[0], cov(0, 0), 1e-4);
  EXPECT_NEAR(g->cov[4], cov(1, 2), 1e-4);
}

}  // namespace
}  // namespace steadymap
