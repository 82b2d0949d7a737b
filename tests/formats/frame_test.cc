// formats/core/frame.h: FRD ↔ FLU (REP-103) for points, covariances and cells, a known cell both ways.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/frame.h"

namespace steadymap {
namespace {

NdtCell known_cell() {
  NdtCell c;
  c.n = 7;
  c.log_odds = 2.5f;
  c.mean = {0.1f, -0.2f, 0.25f};
  c.scatter = {0.5f, 0.01f, -0.02f, 0.4f, 0.03f, 0.2f};
  c.class_points = {4, 2, 1};
  return c;
}

TEST(Frame, KnownCellFrdToFluAndBack) {
  const double v = 0.6;
  const CellKey k{3, 5, -2};  // voxel [1.8, 2.4) × [3.0, 3.6) × [-1.2, -0.6) in FRD
  const NdtCell c = known_cell();
  const CellKey k_flu = to_frame(MapFrame::kFlu, k);
  const NdtCell c_flu = to_frame(MapFrame::kFlu, c);
  EXPECT_EQ(k_flu, (CellKey{3, -6, 1}));  // (−3.6, −3.0] × (0.6, 1.2]: y left, z up
  EXPECT_EQ(c_flu.mean, (std::array<float, 3>{0.1f, 0.2f, -0.25f}));
  EXPECT_EQ(c_flu.scatter, (std::array<float, 6>{0.5f, -0.01f, 0.02f, 0.4f, 0.03f, 0.2f}));
  EXPECT_EQ(c_flu.n, 7u);
  EXPECT_EQ(c_flu.log_odds, 2.5f);
  EXPECT_EQ(c_flu.class_points, c.class_points);
  // The mean in the world: the FRD mean turned by π about x.
  const Eigen::Vector3d m_frd = c.mean_world(k, v), m_flu = c_flu.mean_world(k_flu, v);
  EXPECT_NEAR(m_flu.x(), m_frd.x(), 1e-12);
  EXPECT_NEAR(m_flu.y(), -m_frd.y(), 1e-12);
  EXPECT_NEAR(m_flu.z(), -m_frd.z(), 1e-12);
  EXPECT_TRUE((to_frame(MapFrame::kFlu, c.scatter_matrix()) - c_flu.scatter_matrix()).cwiseAbs().maxCoeff() < 1e-7);
  // And back: bit for bit.
  EXPECT_EQ(to_frame(MapFrame::kFlu, k_flu), k);
  EXPECT_EQ(to_frame(MapFrame::kFlu, c_flu), c);
  EXPECT_EQ(to_frame(MapFrame::kFrd, c), c);
}

TEST(Frame, SubmapAndNames) {
  Submap s{TileKey{0, -1, 0}, {CellKey{0, 0, 0}}, {known_cell()}};
  const Submap f = to_frame(MapFrame::kFlu, s);
  EXPECT_EQ(f.key, s.key);
  EXPECT_EQ(f.keys[0], (CellKey{0, -1, -1}));
  EXPECT_EQ(parse_map_frame("flu"), MapFrame::kFlu);
  EXPECT_STREQ(to_string(parse_map_frame("frd")), "frd");
  EXPECT_THROW(parse_map_frame("enu", "--frame"), InputError);
}

}  // namespace
}  // namespace steadymap
