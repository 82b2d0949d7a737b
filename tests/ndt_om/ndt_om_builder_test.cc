// Known answers for the NDT-OM builder: statistics, the documented free-space updates, submap
// borders, dynamic-object removal, δm selection and thread-count independence.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "steadymap/ndt_om/free_space.h"
#include "steadymap/ndt_om/ndt_om_builder.h"
#include "synthetic_scene.h"

namespace steadymap {
namespace {

using test::base_config;
using test::Box;

TEST(NdtOmBuilder, PointsFromAKnownGaussianInOneCellGiveItsMeanAndCovariance) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const CellKey key{1000, -2000, 3};
  const Eigen::Vector3d center = cell_center(key, 0.6);
  const Eigen::Vector3d mu = center + Eigen::Vector3d(0.05, -0.02, 0.03);
  Eigen::Matrix3d L;
  L << 0.04, 0, 0, 0.01, 0.03, 0, 0.005, 0.0, 0.02;
  MapScan scan;
  scan.origin_world = center + Eigen::Vector3d(-30, 0, 0);
  while (scan.points_world.size() < 50000) {
    const Eigen::Vector3d p = mu + L * Eigen::Vector3d(g(rng), g(rng), g(rng));
    if (cell_key_of(p, 0.6) == key) scan.points_world.push_back(p);
  }
  NdtOmConfig config = base_config();
  NdtOmBuilder builder(config);
  builder.insert(scan);
  const auto cell = builder.cell(key);
  ASSERT_TRUE(cell && cell->stats);
  EXPECT_EQ(cell->stats->n, 50000u);
  EXPECT_NEAR(cell->log_odds, std::min(50000 * config.occupancy.hit_log_odds, config.occupancy.clamp), 1e-5);
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  ASSERT_TRUE(cell_gaussian(*cell->stats, {5, 1e-6}, &mean, &cov));
  EXPECT_LT((center + mean - mu).norm(), 1e-3);  // mean is stored relative to the cell centre
  // The truncation to the cell barely matters at these σ (≤ 0.05 m in a 0.6 m cell).
  EXPECT_LT((cov - L * L.transpose()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_TRUE(cell->stats->class_points == (std::array<std::uint32_t, 3>{0, 0, 0}));  // classes unknown
}

TEST(NdtOmBuilder, TwoScansFuseLikeOneScanOfAllPoints) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 0.6);
  const CellKey key{50, 7, -2};
  const Eigen::Vector3d lo = Eigen::Vector3d(key.x, key.y, key.z) * 0.6;
  MapScan a, b, all;
  a.origin_world = b.origin_world = all.origin_world = lo + Eigen::Vector3d(0.3, 0.3, 10.0);  // rays from above
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng));
    (i < 120 ? a : b).points_world.push_back(p);
    all.points_world.push_back(p);
  }
  NdtOmConfig config = base_config();
  NdtOmBuilder two(config), one(config);
  two.insert(a);
  two.insert(b);
  one.insert(all);
  const auto c2 = two.cell(key), c1 = one.cell(key);
  ASSERT_TRUE(c2 && c2->stats && c1 && c1->stats);
  EXPECT_EQ(c2->stats->n, 300u);
  EXPECT_LT((c2->stats->mean_vector() - c1->stats->mean_vector()).norm(), 1e-6);
  EXPECT_LT((c2->stats->scatter_matrix() - c1->stats->scatter_matrix()).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(NdtOmBuilder, ARayThroughAnEmptyCellLowersItByTheMissConstant) {
  NdtOmConfig config = base_config();
  NdtOmBuilder builder(config);
  MapScan scan;
  scan.origin_world = {0.3, 0.3, 0.3};
  scan.points_world = {{10.3, 0.3, 0.3}, {10.35, 0.32, 0.31}, {10.4, 0.25, 0.3}};  // one end cell, 3 rays
  builder.insert(scan);
  // Cells 0 … 15 are crossed: the walk stops 2 cells = 1.2 m before the bundle's end at x = 10.35,
  // at x = 9.15, inside cell 15 = [9.0, 9.6).
  for (int x = 0; x <= 15; ++x) {
    const auto c = builder.cell({x, 0, 0});
    ASSERT_TRUE(c) << x;
    EXPECT_NEAR(c->log_odds, 3 * config.occupancy.miss_log_odds_empty, 1e-6) << x;
    EXPECT_FALSE(c->stats);
  }
  EXPECT_FALSE(builder.cell({16, 0, 0}));  // within 1.2 m of the end: not carved
  const auto end = builder.cell({17, 0, 0});
  ASSERT_TRUE(end && end->stats);
  EXPECT_NEAR(end->log_odds, 3 * config.occupancy.hit_log_odds, 1e-6);
  // Free cells are not exported by default.
  const Submap s = builder.take_submap(config.tiling.tile_of_cell({17, 0, 0}, 0.6));
  ASSERT_EQ(s.keys.size(), 1u);
  EXPECT_EQ(s.keys[0], (CellKey{17, 0, 0}));
}

TEST(NdtOmBuilder, ARayThroughAGaussianLowersItByTheDocumentedAmount) {
  NdtOmConfig config = base_config();
  config.bundle_rays = false;
  NdtOmBuilder builder(config);
  // A flat patch of 20 points in cell (10, 0, 0), seen from above so no ray crosses it.
  const CellKey key{10, 0, 0};
  const Eigen::Vector3d center = cell_center(key, 0.6);
  MapScan patch;
  patch.origin_world = center + Eigen::Vector3d(0, 0, 20);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) patch.points_world.push_back(center + Eigen::Vector3d(-0.2 + 0.1 * i, -0.15 + 0.1 * j, 0.0));
  builder.insert(patch);
  const auto before = builder.cell(key);
  ASSERT_TRUE(before && before->stats);
  EXPECT_NEAR(before->log_odds, 20 * config.occupancy.hit_log_odds, 1e-4);

  // One ray along x through the patch's mean, ending 9.3 m beyond it.
  const Eigen::Vector3d mean = center + before->stats->mean_vector();
  MapScan ray;
  ray.origin_world = mean - Eigen::Vector3d(6.0, 0, 0);
  ray.points_world = {mean + Eigen::Vector3d(9.3, 0, 0)};
  builder.insert(ray);
  // Expected (CONVENTIONS §3): the ray passes through μ, so lik = 1 before the end-point discount;
  // d = 9.3 m from μ to the end, σ = 0.06 + 6/60 = 0.16 m → discount ≈ 1; l′ = 0.1 + 0.5 = 0.6.
  const double sigma = config.occupancy.sensor_noise + 6.0 / config.occupancy.range_noise_divisor;
  const double lik = 1.0 - std::exp(-0.5 * 9.3 * 9.3 / (sigma * sigma));
  const double l = config.occupancy.free_lik_scale * lik + 0.5;
  const auto after = builder.cell(key);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->log_odds - before->log_odds, std::log((1 - l) / l), 1e-6);
  EXPECT_NEAR(after->log_odds - before->log_odds, std::log(0.4 / 0.6), 1e-6);
}

TEST(FreeSpace, GaussianUpdateIsSkippedNearTheRayEndAndFarFromTheMean) {
  OccupancyParams p;
  RayGaussian g;
  g.mean_world = {10, 0, 0};
  g.information = Eigen::Matrix3d::Identity() / (0.1 * 0.1);
  // Ray ending at the mean: the maximum-likelihood point is the end point itself → no update.
  EXPECT_EQ(gaussian_free_update(g, {0, 0, 0}, {10, 0, 0}, p), 0.0);
  // Ray passing 0.5 m beside the mean: lik = exp(−½·25) < 0.3 → no update.
  EXPECT_EQ(gaussian_free_update(g, {0, 0.5, 0}, {20, 0.5, 0}, p), 0.0);
  // Ray passing 0.05 m beside: lik = exp(−½·0.25) ≈ 0.8825 → log((1 − l′)/l′), l′ = 0.58825.
  const double l = 0.1 * std::exp(-0.125) + 0.5;
  EXPECT_NEAR(gaussian_free_update(g, {0, 0.05, 0}, {20, 0.05, 0}, p), std::log((1 - l) / l), 1e-6);
}

TEST(NdtOmBuilder, ACellOnASubmapBorderLandsInExactlyOneSubmap) {
  NdtOmConfig config = base_config();
  NdtOmBuilder builder(config);
  // Voxel 333 spans x ∈ [199.8, 200.4): it straddles the tile border x = 200; its centre 200.1 is in tile 1.
  MapScan scan;
  scan.origin_world = {199.9, 10.0, 0.3};
  for (int i = 0; i < 10; ++i) scan.points_world.push_back({199.85 + 0.01 * i, 10.1, -0.1});
  scan.points_world.push_back({200.3, 10.1, -0.1});
  builder.insert(scan);
  const CellKey key{333, 16, -1};
  ASSERT_EQ(cell_key_of({199.9, 10.1, -0.1}, 0.6), key);
  ASSERT_EQ(cell_key_of({200.3, 10.1, -0.1}, 0.6), key);
  std::size_t found = 0;
  for (const TileKey& t : builder.tiles()) {
    const Submap s = builder.snapshot_submap(t);
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      if (s.keys[i] != key) continue;
      ++found;
      EXPECT_EQ(t, (TileKey{1, 0, 0}));
      EXPECT_EQ(s.cells[i].n, 11u);
    }
  }
  EXPECT_EQ(found, 1u);
}

std::vector<Box> wall_and_car(bool car_present, DynamicClass car_class) {
  std::vector<Box> boxes = {{{20.0, -8.0, -2.0}, {20.6, 8.0, 3.0}, DynamicClass::kStatic}};
  if (car_present) boxes.push_back({{10.0, -1.0, -1.0}, {14.0, 1.0, 0.5}, car_class});
  return boxes;
}

MapScan scan_of(const std::vector<Box>& boxes) {
  return test::cast_scan(boxes, {0.0, 0.0, 0.0}, -0.6, 0.6, 240, -0.15, 0.15, 40);
}

TEST(NdtOmBuilder, CellsOfACarThatDrivesAwayFallBelowZero) {
  NdtOmBuilder builder(base_config());
  for (int i = 0; i < 5; ++i) builder.insert(scan_of(wall_and_car(true, DynamicClass::kDynamic)));
  const CellKey car_face = cell_key_of({10.05, 0.0, 0.0}, 0.6);
  const CellKey wall = cell_key_of({20.05, 0.0, 0.0}, 0.6);
  ASSERT_GT(builder.cell(car_face)->log_odds, 0.0f);
  for (int i = 0; i < 20; ++i) builder.insert(scan_of(wall_and_car(false, DynamicClass::kDynamic)));
  const auto car = builder.cell(car_face);
  ASSERT_TRUE(car);
  EXPECT_LT(car->log_odds, 0.0f);
  EXPECT_FALSE(car->stats);  // its statistics were dropped with its Gaussian
  const auto w = builder.cell(wall);
  ASSERT_TRUE(w && w->stats);
  EXPECT_GT(w->log_odds, 0.0f);
  // Every cell that held car points is now below zero.
  for (double y = -0.9; y <= 0.9; y += 0.3) {
    for (double z = -0.9; z <= 0.4; z += 0.3) {
      const auto c = builder.cell(cell_key_of({10.05, y, z}, 0.6));
      if (c) {
        EXPECT_LT(c->log_odds, 0.0f) << y << " " << z;
      }
    }
  }
}

TEST(NdtOmBuilder, AParkedCarIsInTheBaselineMapButNotInTheStaticMap) {
  NdtOmConfig baseline = base_config(), stat = base_config();
  stat.map_classes = ClassSet::static_only();
  NdtOmBuilder b(baseline), s(stat);
  for (int i = 0; i < 5; ++i) {
    const MapScan scan = scan_of(wall_and_car(true, DynamicClass::kSemiStatic));
    b.insert(scan);
    s.insert(scan);
  }
  const CellKey car_face = cell_key_of({10.05, 0.0, 0.0}, 0.6);
  const CellKey wall_top = cell_key_of({20.05, 0.0, 2.5}, 0.6);
  const auto bc = b.cell(car_face);
  ASSERT_TRUE(bc && bc->stats);
  EXPECT_GT(bc->log_odds, 0.0f);
  EXPECT_EQ(bc->stats->class_points[1], bc->stats->n);  // all its points are semi-static
  const auto sc = s.cell(car_face);
  EXPECT_TRUE(!sc || !sc->stats);
  EXPECT_TRUE(s.cell(wall_top) && s.cell(wall_top)->stats);
  // The rays that ended on the car still carved the space in front of it in the static map.
  const auto front = s.cell(cell_key_of({5.0, 0.0, 0.0}, 0.6));
  ASSERT_TRUE(front);
  EXPECT_LT(front->log_odds, 0.0f);
}

std::vector<Submap> snapshot(const NdtOmBuilder& b) {
  std::vector<Submap> out;
  for (const TileKey& t : b.tiles()) out.push_back(b.snapshot_submap(t));
  return out;
}

void expect_identical(const std::vector<Submap>& a, const std::vector<Submap>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].key, b[i].key);
    ASSERT_EQ(a[i].keys.size(), b[i].keys.size());
    for (std::size_t j = 0; j < a[i].keys.size(); ++j) {
      ASSERT_EQ(a[i].keys[j], b[i].keys[j]);
      ASSERT_EQ(a[i].cells[j], b[i].cells[j]) << "cell " << j;
    }
  }
}

TEST(NdtOmBuilder, OneAndTwoThreadsGiveIdenticalMaps) {
  std::vector<Box> boxes = {{{20, -30, -2}, {21, 30, 6}, DynamicClass::kStatic},
                            {{-40, -30, -2}, {40, 30, -1.5}, DynamicClass::kStatic},
                            {{8, 3, -1.5}, {12, 5, 0}, DynamicClass::kSemiStatic},
                            {{5, -6, -1.5}, {6, -5, 0.3}, DynamicClass::kDynamic}};
  for (bool bundle : {true, false}) {
    NdtOmConfig one = base_config(), two = base_config();
    one.bundle_rays = two.bundle_rays = bundle;
    two.num_threads = 2;
    NdtOmBuilder b1(one), b2(two);
    for (int k = 0; k < 6; ++k) {
      const MapScan scan = test::cast_scan(boxes, {-4.0 + 1.7 * k, 0.3 * k, 0.2}, -3.1, 3.1, 360, -0.4, 0.2, 24);
      b1.insert(scan);
      b2.insert(scan);
    }
    expect_identical(snapshot(b1), snapshot(b2));
    EXPECT_EQ(b1.counters().voxels_traversed, b2.counters().voxels_traversed);
  }
}

TEST(NdtOmBuilder, SnapshotAndRestoreContinueIdentically) {
  std::vector<Box> boxes = {{{15, -20, -2}, {16, 20, 4}, DynamicClass::kStatic},
                            {{-30, -20, -2}, {30, 20, -1.6}, DynamicClass::kStatic}};
  NdtOmBuilder whole(base_config()), first(base_config()), resumed(base_config());
  for (int k = 0; k < 6; ++k) {
    const MapScan scan = test::cast_scan(boxes, {1.0 * k, 0.0, 0.0}, -3.1, 3.1, 180, -0.4, 0.2, 16);
    whole.insert(scan);
    if (k < 3) first.insert(scan);
    if (k == 3) resumed.restore(snapshot(first), first.counters());
    if (k >= 3) resumed.insert(scan);
  }
  expect_identical(snapshot(whole), snapshot(resumed));
  EXPECT_EQ(whole.counters().points_fused, resumed.counters().points_fused);
}

TEST(NdtOmBuilder, InvalidConfigIsRefusedNamingTheField) {
  NdtOmConfig c;
  c.occupancy.free_lik_scale = 0.7;
  try {
    NdtOmBuilder b(c);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("free_lik_scale"), std::string::npos);
  }
}

}  // namespace
}  // namespace steadymap
