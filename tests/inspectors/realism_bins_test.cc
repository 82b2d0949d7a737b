// The kept share split by the scan's semi-static share, on hand-built scans whose semi-static share
// and kept share are known: a static wall across the heading and a semi-static wall in front of it,
// in cells of their own, each point adding 1 to I_xx, so kept = static / (static + semi-static).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "steadymap/inspectors/realism.h"
#include "steadymap/inspectors/realism_report.h"

namespace steadymap {
namespace {

using Points = std::vector<Eigen::Vector3f>;

/// A wall across the heading at x = `at`, y in [−half, half), z in [z0, z1), on a 0.1 m grid at
/// cell centres ± 0.05 k (6 × 6 points per 0.6 m cell).
Points wall_across(double at, double half, double z0, double z1) {
  Points p;
  for (double u = -half + 0.05; u < half; u += 0.1) {
    for (double z = z0 + 0.05; z < z1; z += 0.1) p.emplace_back(float(at), float(u), float(z));
  }
  return p;
}

/// 1800 static points at x = 8.1 and a semi-static wall at x = 5.1 of 2·half × height.
ScanRealism scan_with(double half, double height) {
  Points points = wall_across(8.1, 3.0, -1.2, 1.8);
  std::vector<RealismClass> classes(points.size(), RealismClass::kStatic);
  if (half > 0) {
    const Points box = wall_across(5.1, half, -1.2, -1.2 + height);
    points.insert(points.end(), box.begin(), box.end());
    classes.insert(classes.end(), box.size(), RealismClass::kSemiStatic);
  }
  return scan_realism(points, classes);
}

TEST(RealismBins, BinEdgesBelongToTheUpperBin) {
  const std::vector<double> edges{0.03, 0.08, 0.15};
  EXPECT_EQ(semi_static_bin(0.0, edges), 0);
  EXPECT_EQ(semi_static_bin(0.0299, edges), 0);
  EXPECT_EQ(semi_static_bin(0.03, edges), 1);
  EXPECT_EQ(semi_static_bin(0.0799, edges), 1);
  EXPECT_EQ(semi_static_bin(0.08, edges), 2);
  EXPECT_EQ(semi_static_bin(0.15, edges), 3);
  EXPECT_EQ(semi_static_bin(0.9, edges), 3);
  EXPECT_EQ(semi_static_bin(std::nan(""), edges), -1);
}

TEST(RealismBins, KeptSharePerBinOfHandBuiltScans) {
  // Semi-static points 0, 72, 144, 288, 576 beside 1800 static ones: shares 0, 3.8 %, 7.4 %, 13.8 %,
  // 24.2 %; kept shares 1, 1800/1872, 1800/1944, 1800/2088, 1800/2376.
  std::vector<ScanRealism> scans{scan_with(0, 0), scan_with(0.6, 0.6), scan_with(0.6, 1.2), scan_with(0.6, 2.4), scan_with(1.2, 2.4)};
  ASSERT_EQ(scans[2].semi_static_points, 144u);
  EXPECT_NEAR(scans[2].semi_static_share(), 144.0 / 1944, 1e-12);
  EXPECT_NEAR(scans[2].kept_share(), 1800.0 / 1944, 1e-9);
  scans.push_back(scan_realism(wall_across(8.1, 3.0, -1.2, 1.8), {}));  // no classes: in no bin
  const std::vector<KeptSummary> bins = kept_by_semi_static_bin(scans, {0.03, 0.08, 0.15});
  ASSERT_EQ(bins.size(), 4u);
  EXPECT_EQ(bins[0].scans, 1u);
  EXPECT_NEAR(bins[0].median, 1.0, 1e-9);
  EXPECT_EQ(bins[1].scans, 2u);
  EXPECT_NEAR(bins[1].median, 0.5 * (1800.0 / 1872 + 1800.0 / 1944), 1e-9);
  EXPECT_NEAR(bins[1].p10, 1800.0 / 1944 + 0.1 * (1800.0 / 1872 - 1800.0 / 1944), 1e-9);
  EXPECT_EQ(bins[2].scans, 1u);
  EXPECT_NEAR(bins[2].median, 1800.0 / 2088, 1e-9);
  EXPECT_EQ(bins[3].scans, 1u);
  EXPECT_NEAR(bins[3].median, 1800.0 / 2376, 1e-9);
  // No edges: one bin of all scans with classes.
  const std::vector<KeptSummary> one = kept_by_semi_static_bin(scans, {});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].scans, 5u);
}

TEST(RealismBins, EdgesAreChecked) {
  RealismConfig c;
  c.semi_static_edges = {0.08, 0.03};
  EXPECT_NE(c.validate().find("semi_static_edges"), std::string::npos);
  c.semi_static_edges = {0.0};
  EXPECT_NE(c.validate().find("semi_static_edges"), std::string::npos);
}

}  // namespace
}  // namespace steadymap
