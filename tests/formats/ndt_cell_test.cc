// Known answers for the NDT cell: Gaussian of known points, exact merge, regularisation.
#include <gtest/gtest.h>

#include <random>

#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/ndt_cell.h"

namespace steadymap {
namespace {

TEST(NdtCell, IsCompact) { EXPECT_LE(sizeof(NdtCell), 64u); }

TEST(NdtCell, PointsFromAKnownGaussianGiveItsMeanAndCovariance) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Vector3d mu(1000.3, -2000.2, 1.1);
  Eigen::Matrix3d L;
  L << 0.10, 0, 0, 0.03, 0.05, 0, 0.01, 0.0, 0.02;
  PointBatch batch(Eigen::Vector3d(1000.2, -2000.1, 1.0));
  for (int i = 0; i < 200000; ++i) batch.add(mu + L * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  NdtCell cell;
  merge_statistics(&cell, batch.n(), batch.mean_offset(), batch.scatter());
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  ASSERT_TRUE(cell_gaussian(cell, {5, 1e-6}, &mean, &cov));
  EXPECT_LT((Eigen::Vector3d(1000.2, -2000.1, 1.0) + mean - mu).norm(), 1e-3);
  EXPECT_LT((cov - L * L.transpose()).cwiseAbs().maxCoeff(), 2e-4);
}

TEST(NdtCell, MergeOfTwoBatchesEqualsTheBatchOfAllPoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const Eigen::Vector3d ref(300.3, 120.9, -0.3);
  PointBatch a(ref), b(ref), all(ref);
  for (int i = 0; i < 37; ++i) {
    Eigen::Vector3d p = ref + Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
    (i < 11 ? a : b).add(p);
    all.add(p);
  }
  NdtCell merged, whole;
  merge_statistics(&merged, a.n(), a.mean_offset(), a.scatter());
  merge_statistics(&merged, b.n(), b.mean_offset(), b.scatter());
  merge_statistics(&whole, all.n(), all.mean_offset(), all.scatter());
  EXPECT_EQ(merged.n, 37u);
  EXPECT_LT((merged.mean_vector() - whole.mean_vector()).norm(), 1e-7);
  EXPECT_LT((merged.scatter_matrix() - whole.scatter_matrix()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(NdtCell, MergeCellsAddsOccupancyAndClassCounts) {
  NdtCell a, b;
  merge_statistics(&a, 3, Eigen::Vector3d(0, 0, 0), Eigen::Matrix3d::Identity());
  merge_statistics(&b, 1, Eigen::Vector3d(4, 0, 0), Eigen::Matrix3d::Zero());
  a.log_odds = 1.0f, b.log_odds = -0.5f;
  a.class_points = {3, 0, 0}, b.class_points = {0, 1, 0};
  merge_cells(&a, b);
  EXPECT_EQ(a.n, 4u);
  EXPECT_FLOAT_EQ(a.log_odds, 0.5f);
  EXPECT_EQ(a.class_points, (std::array<std::uint32_t, 3>{3, 1, 0}));
  EXPECT_NEAR(a.mean[0], 1.0, 1e-6);
  // S = I + 0 + 3·1/4 · (−4)² e_x e_xᵀ  →  S_xx = 1 + 12.
  EXPECT_NEAR(a.scatter_matrix()(0, 0), 13.0, 1e-5);
}

TEST(NdtCell, FewPointsOrDegenerateGiveNoGaussian) {
  NdtCell c;
  merge_statistics(&c, 4, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  Eigen::Vector3d mean;
  Eigen::Matrix3d cov;
  EXPECT_FALSE(cell_gaussian(c, {5, 0.01}, &mean, &cov));
  EXPECT_TRUE(cell_gaussian(c, {4, 0.01}, &mean, &cov));
  NdtCell flat;
  merge_statistics(&flat, 10, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
  EXPECT_FALSE(cell_gaussian(flat, {5, 0.01}, &mean, &cov));
}

TEST(NdtCell, RegularisationRaisesSmallEigenvalues) {
  Eigen::Matrix3d cov = Eigen::Vector3d(1.0, 1e-6, 0.5).asDiagonal();
  ASSERT_TRUE(regularize_covariance(&cov, 0.01));
  EXPECT_NEAR(cov(1, 1), 0.01, 1e-12);
  EXPECT_NEAR(cov(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(cov(2, 2), 0.5, 1e-12);
}

TEST(CellKey, HalfOpenBoundsAndOneTilePerCell) {
  EXPECT_EQ(cell_key_of({0.0, -0.0001, 0.6}, 0.6), (CellKey{0, -1, 1}));
  Tiling tiling;
  // A cell straddling x = 200 m (cells are 0.6 m, 200 / 0.6 is not whole) lands in one tile only,
  // the one holding its centre.
  const CellKey straddling = cell_key_of({199.9, 1.0, 0.0}, 0.6);  // spans [199.8, 200.4), centre 200.1
  EXPECT_EQ(straddling.x, 333);
  EXPECT_EQ(tiling.tile_of_cell(straddling, 0.6), (TileKey{1, 0, 0}));
  const CellKey previous{332, straddling.y, straddling.z};  // spans [199.2, 199.8)
  EXPECT_EQ(tiling.tile_of_cell(previous, 0.6), (TileKey{0, 0, 0}));
  EXPECT_EQ(tiling.tile_of({0, 0, -10.0}), (TileKey{0, 0, 0}));
  EXPECT_EQ(tiling.tile_of({0, 0, -10.0001}), (TileKey{0, 0, -1}));
}

}  // namespace
}  // namespace steadymap
