// Exact voxel traversal: known answers and agreement with a brute-force intersection test.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "steadymap/ndt_om/ray_traversal.h"

namespace steadymap {
namespace {

std::vector<CellKey> walk(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double voxel) {
  std::vector<CellKey> out;
  const int n = traverse_voxels(a, b, voxel, [&](const CellKey& k) { out.push_back(k); });
  EXPECT_EQ(n, static_cast<int>(out.size()));
  return out;
}

TEST(RayTraversal, AxisAlignedRayVisitsEachCellOnce) {
  const auto cells = walk({0.1, 0.3, 0.3}, {2.9, 0.3, 0.3}, 0.6);
  ASSERT_EQ(cells.size(), 5u);  // x cells 0..4 ([0, 0.6) … [2.4, 3.0))
  for (int i = 0; i < 5; ++i) EXPECT_EQ(cells[i], (CellKey{i, 0, 0}));
  const auto back = walk({-0.1, -0.1, 5.0}, {-1.3, -0.1, 5.0}, 0.6);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], (CellKey{-1, -1, 8}));
  EXPECT_EQ(back[2], (CellKey{-3, -1, 8}));
}

TEST(RayTraversal, SegmentInsideOneCellVisitsOnlyIt) {
  const auto cells = walk({0.2, 0.2, 0.2}, {0.25, 0.3, 0.1}, 0.6);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0], (CellKey{0, 0, 0}));
}

TEST(RayTraversal, DiagonalIn2DCrossesTheExpectedCells) {
  // (0.1, 0.2) → (1.1, 1.3) at voxel 1: y = 1 is crossed at t = 0.8/1.1 ≈ 0.73, x = 1 at t = 0.9.
  const auto cells = walk({0.1, 0.2, 0.5}, {1.1, 1.3, 0.5}, 1.0);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0], (CellKey{0, 0, 0}));
  EXPECT_EQ(cells[1], (CellKey{0, 1, 0}));
  EXPECT_EQ(cells[2], (CellKey{1, 1, 0}));
}

bool segment_hits_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                      double eps) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (a[i] < lo[i] - eps || a[i] > hi[i] + eps) return false;
      continue;
    }
    double u = (lo[i] - eps - a[i]) / d[i], v = (hi[i] + eps - a[i]) / d[i];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u), t1 = std::min(t1, v);
  }
  return t0 <= t1;
}

TEST(RayTraversal, AgreesWithBruteForceOnRandomSegments) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  const double voxel = 0.6;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), 0.1 * u(rng)), b(u(rng), u(rng), 0.1 * u(rng));
    const auto cells = walk(a, b, voxel);
    const std::set<CellKey> visited(cells.begin(), cells.end());
    ASSERT_EQ(visited.size(), cells.size()) << "a cell visited twice";
    EXPECT_EQ(cells.front(), cell_key_of(a, voxel));
    EXPECT_EQ(cells.back(), cell_key_of(b, voxel));
    // Consecutive cells are face neighbours.
    for (std::size_t i = 1; i < cells.size(); ++i) {
      const int l1 = std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y) +
                     std::abs(cells[i].z - cells[i - 1].z);
      ASSERT_EQ(l1, 1);
    }
    // Every visited cell touches the segment; every cell a fine sampling of it meets is visited.
    for (const CellKey& k : cells) {
      const Eigen::Vector3d lo = Eigen::Vector3d(k.x, k.y, k.z) * voxel;
      EXPECT_TRUE(segment_hits_box(a, b, lo, lo + Eigen::Vector3d::Constant(voxel), 1e-9));
    }
    const int samples = 20000;
    for (int s = 0; s <= samples; ++s) {
      const Eigen::Vector3d p = a + (b - a) * (double(s) / samples);
      ASSERT_TRUE(visited.count(cell_key_of(p, voxel))) << "trial " << trial << " sample " << s;
    }
  }
}

}  // namespace
}  // namespace steadymap
