// The scan NDT: statistics per cell at the map resolution, what is counted and not used, and
// the deterministic subsampling.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/formats/core/ndt_cell.h"
#include "steadymap/localizer/scan_ndt.h"

namespace steadymap {
namespace {

Eigen::Matrix3Xf to_matrix(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Matrix3Xf m(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  return m;
}

TEST(ScanNdt, OneGaussianPerCellWithEnoughPoints) {
  std::vector<Eigen::Vector3f> pts;
  // Six points in the cell [1.2, 1.8) × [0, 0.6) × [0, 0.6), three in another, one NaN.
  for (int i = 0; i < 6; ++i) pts.emplace_back(1.3f + 0.08f * i, 0.1f + 0.05f * (i % 3), 0.2f + 0.03f * (i % 2));
  for (int i = 0; i < 3; ++i) pts.emplace_back(5.1f, 5.1f + 0.1f * i, 0.1f);
  pts.emplace_back(std::nanf(""), 0.0f, 0.0f);
  ScanNdtBuilder builder(0.6, 5, 0.01);
  ScanNdtStats stats;
  const auto& cells = builder.build(to_matrix(pts), 0, &stats);
  EXPECT_EQ(stats.points, 10u);
  EXPECT_EQ(stats.points_non_finite, 1u);
  EXPECT_EQ(stats.cells, 2u);
  EXPECT_EQ(stats.cells_with_enough_points, 1u);
  ASSERT_EQ(cells.size(), 1u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < 6; ++i) mean += pts[i].cast<double>();
  mean /= 6.0;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 6; ++i) cov += (pts[i].cast<double>() - mean) * (pts[i].cast<double>() - mean).transpose();
  cov /= 5.0;
  ASSERT_TRUE(regularize_covariance(&cov, 0.01));
  EXPECT_EQ(cells[0].n, 6u);
  EXPECT_LT((cells[0].mean_vehicle - mean).norm(), 1e-6);
  EXPECT_LT((cells[0].cov_vehicle - cov).norm(), 1e-6);
}

TEST(ScanNdt, SubsamplingKeepsEveryKthCellInKeyOrder) {
  std::vector<Eigen::Vector3f> pts;
  for (int c = 0; c < 100; ++c) {
    for (int i = 0; i < 6; ++i) pts.emplace_back(0.6f * c + 0.1f + 0.07f * i, 0.1f + 0.06f * (i % 3), 0.3f + 0.05f * (i % 2));
  }
  ScanNdtBuilder builder(0.6, 5, 0.01);
  ScanNdtStats stats;
  const std::vector<ScanCell> all = builder.build(to_matrix(pts), 0, &stats);
  ASSERT_EQ(all.size(), 100u);
  const auto& some = builder.build(to_matrix(pts), 10, &stats);
  ASSERT_EQ(some.size(), 10u);
  EXPECT_EQ(stats.cells_with_enough_points, 100u);
  EXPECT_EQ(stats.cells_used, 10u);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(some[i].mean_vehicle, all[10 * i].mean_vehicle);
  // The same points in another order give the same cells.
  std::reverse(pts.begin(), pts.end());
  const auto& reversed = builder.build(to_matrix(pts), 10, &stats);
  for (std::size_t i = 0; i < 10; ++i) EXPECT_LT((reversed[i].mean_vehicle - all[10 * i].mean_vehicle).norm(), 1e-12);
}

TEST(ScanNdt, EmptyScanGivesNoCells) {
  ScanNdtBuilder builder(0.6, 5, 0.01);
  ScanNdtStats stats;
  EXPECT_TRUE(builder.build(Eigen::Matrix3Xf(3, 0), 0, &stats).empty());
  EXPECT_EQ(stats.points, 0u);
}

}  // namespace
}  // namespace steadymap
