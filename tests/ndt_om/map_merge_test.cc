// Known answers for the exact merge of maps (map_merge.h): where one build of two traversals and the
// merge of their separate builds agree cell by cell (every update a hit, clamping included), and
// where they differ by design (the later traversal's rays carving the earlier one's cells).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "steadymap/ndt_om/map_merge.h"
#include "steadymap/ndt_om/ndt_om_builder.h"
#include "synthetic_scene.h"

namespace steadymap {
namespace {

using test::base_config;
using test::Box;

/// Free space carves nothing: no ray changes a log-odds (a cell without a Gaussian gets 0, the
/// Gaussian-aware update never reaches its likelihood threshold of 1).
NdtOmConfig hits_only(double clamp) {
  NdtOmConfig c = base_config();
  c.occupancy.miss_log_odds_empty = 0.0;
  c.occupancy.free_lik_min = 1.0;
  c.occupancy.clamp = clamp;
  return c;
}

std::vector<Box> street() {
  return {{{20, -30, -2}, {21, 30, 6}, DynamicClass::kStatic},
          {{-40, -30, -2}, {40, 30, -1.5}, DynamicClass::kStatic},
          {{8, 3, -1.5}, {12, 5, 0}, DynamicClass::kSemiStatic},
          {{5, -6, -1.5}, {6, -5, 0.3}, DynamicClass::kDynamic}};
}

/// Scans of the street from a line of origins, offset sideways by `y` (two traversals of one road).
std::vector<MapScan> traversal(double y) {
  std::vector<MapScan> scans;
  for (int k = 0; k < 5; ++k) scans.push_back(test::cast_scan(street(), {-4.0 + 1.9 * k, y, 0.2}, -3.1, 3.1, 300, -0.4, 0.2, 20));
  return scans;
}

/// Every exported cell of a builder after the scans, by key.
std::map<CellKey, NdtCell> build(const NdtOmConfig& config, const std::vector<std::vector<MapScan>>& traversals) {
  NdtOmBuilder b(config);
  for (const auto& scans : traversals)
    for (const MapScan& s : scans) b.insert(s);
  std::map<CellKey, NdtCell> cells;
  for (const TileKey& t : b.tiles()) {
    const Submap s = b.take_submap(t);
    for (std::size_t i = 0; i < s.keys.size(); ++i) cells[s.keys[i]] = s.cells[i];
  }
  return cells;
}

std::vector<Submap> submaps(const NdtOmConfig& config, const std::vector<MapScan>& scans) {
  NdtOmBuilder b(config);
  for (const MapScan& s : scans) b.insert(s);
  std::vector<Submap> out;
  for (const TileKey& t : b.tiles()) out.push_back(b.take_submap(t));
  return out;
}

/// The merge of two maps (submap lists), tile by tile, by key.
std::map<CellKey, NdtCell> merge(const NdtOmConfig& config, const std::vector<Submap>& a, const std::vector<Submap>& b) {
  std::map<TileKey, std::vector<Submap>> by_tile;
  for (const Submap& s : a) by_tile[s.key].push_back(s);
  for (const Submap& s : b) by_tile[s.key].push_back(s);
  std::map<CellKey, NdtCell> cells;
  for (const auto& [tile, parts] : by_tile) {
    const Submap m = merge_submaps(tile, parts, config);
    for (std::size_t i = 0; i < m.keys.size(); ++i) cells[m.keys[i]] = m.cells[i];
  }
  return cells;
}

TEST(MapMerge, WhenEveryUpdateIsAHitTheMergeIsTheJointBuildCellByCell) {
  for (double clamp : {25.0, 2.0}) {  // 2: most wall cells saturate, in both maps and in the joint build
    const NdtOmConfig config = hits_only(clamp);
    const std::map<CellKey, NdtCell> joint = build(config, {traversal(0.0), traversal(1.3)});
    const std::map<CellKey, NdtCell> merged = merge(config, submaps(config, traversal(0.0)), submaps(config, traversal(1.3)));
    ASSERT_EQ(joint.size(), merged.size()) << "clamp " << clamp;
    int saturated = 0;
    for (const auto& [key, j] : joint) {
      const auto it = merged.find(key);
      ASSERT_NE(it, merged.end());
      const NdtCell& m = it->second;
      EXPECT_EQ(m.n, j.n);
      EXPECT_EQ(m.class_points, j.class_points);
      EXPECT_LT((m.mean_vector() - j.mean_vector()).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LT((m.scatter_matrix() - j.scatter_matrix()).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, j.scatter_matrix().norm()));
      EXPECT_NEAR(m.log_odds, j.log_odds, 1e-6 * std::max(1.0f, std::abs(j.log_odds)));
      saturated += j.log_odds == static_cast<float>(clamp);
    }
    EXPECT_GT(saturated, clamp == 2.0 ? 100 : -1) << "the clamp case must clamp";
  }
}

TEST(MapMerge, TheMergeDoesNotDependOnTheInputOrderTheJointBuildDoes) {
  const NdtOmConfig config = base_config();  // free space carved as in every real build
  const std::vector<Submap> a = submaps(config, traversal(0.0)), b = submaps(config, traversal(1.3));
  const std::map<CellKey, NdtCell> ab = merge(config, a, b), ba = merge(config, b, a);
  ASSERT_EQ(ab.size(), ba.size());
  for (const auto& [key, cell] : ab) EXPECT_EQ(ba.at(key), cell);  // bit for bit
  const std::map<CellKey, NdtCell> joint_ab = build(config, {traversal(0.0), traversal(1.3)});
  const std::map<CellKey, NdtCell> joint_ba = build(config, {traversal(1.3), traversal(0.0)});
  int differ = 0;
  for (const auto& [key, cell] : joint_ab) differ += !joint_ba.count(key) || joint_ba.at(key).log_odds != cell.log_odds;
  EXPECT_GT(differ, 0) << "the later traversal's rays carve the earlier one's cells";
}

// CONVENTIONS §3: one ray of traversal B through a cell that only traversal A hit. The joint build
// lowers the cell by the Gaussian-aware update (the ray passes through the mean: log(0.4/0.6));
// B's own map has no points there, so the merge keeps A's log-odds.
TEST(MapMerge, ARayOfOneTraversalThroughTheOthersCellIsWhatTheMergeLeavesOut) {
  NdtOmConfig config = base_config();
  config.bundle_rays = false;
  const CellKey key{10, 0, 0};
  const Eigen::Vector3d center = cell_center(key, 0.6);
  MapScan patch;  // traversal A: 20 points seen from above, so none of its rays crosses the cell
  patch.origin_world = center + Eigen::Vector3d(0, 0, 20);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) patch.points_world.push_back(center + Eigen::Vector3d(-0.2 + 0.1 * i, -0.15 + 0.1 * j, 0.0));
  const Eigen::Vector3d mean = center;  // of the 5 x 4 grid of points around the centre
  MapScan ray;  // traversal B: one ray along x through the patch's mean, ending 9.3 m beyond it
  ray.origin_world = mean - Eigen::Vector3d(6.0, 0, 0);
  ray.points_world = {mean + Eigen::Vector3d(9.3, 0, 0)};
  const std::map<CellKey, NdtCell> joint = build(config, {{patch}, {ray}});
  const std::map<CellKey, NdtCell> merged = merge(config, submaps(config, {patch}), submaps(config, {ray}));
  const NdtCell& j = joint.at(key);
  const NdtCell& m = merged.at(key);
  EXPECT_EQ(m.n, 20u);
  EXPECT_EQ(j.n, 20u);
  EXPECT_NEAR(m.log_odds, 20 * config.occupancy.hit_log_odds, 1e-4);  // A's, untouched
  EXPECT_NEAR(j.log_odds - m.log_odds, std::log(0.4 / 0.6), 1e-4);
}

// The order effect that changes cells, not only log-odds: a car parked in traversal A, gone in B.
// Joint A then B: B's rays carve the car's cells to ≤ 0 and their statistics are dropped. Merge:
// B's map has no points there, so A's car cells stay as A left them.
TEST(MapMerge, ACarGoneInTheLaterTraversalStaysInTheMergeButNotInTheJointBuild) {
  const NdtOmConfig config = base_config();
  const std::vector<Box> with_car = {{{20.0, -8.0, -2.0}, {20.6, 8.0, 3.0}, DynamicClass::kStatic},
                                     {{10.0, -1.0, -1.0}, {14.0, 1.0, 0.5}, DynamicClass::kSemiStatic}};
  const std::vector<Box> without_car = {with_car.front()};
  std::vector<MapScan> a, b;
  for (int i = 0; i < 5; ++i) a.push_back(test::cast_scan(with_car, {0, 0, 0}, -0.6, 0.6, 240, -0.15, 0.15, 40));
  for (int i = 0; i < 20; ++i) b.push_back(test::cast_scan(without_car, {0, 0, 0}, -0.6, 0.6, 240, -0.15, 0.15, 40));
  const CellKey car_face = cell_key_of({10.05, 0.0, 0.0}, 0.6);
  const std::map<CellKey, NdtCell> joint = build(config, {a, b});
  const std::map<CellKey, NdtCell> only_a = build(config, {a});
  const std::map<CellKey, NdtCell> merged = merge(config, submaps(config, a), submaps(config, b));
  EXPECT_EQ(joint.count(car_face), 0u);
  ASSERT_EQ(merged.count(car_face), 1u);
  EXPECT_EQ(merged.at(car_face), only_a.at(car_face));
}

TEST(MapMerge, ACellWhoseSumFallsToZeroOrBelowLosesItsStatisticsAsInTheBuilder) {
  NdtCell occupied;
  occupied.n = 6;
  occupied.log_odds = 1.0f;
  occupied.set_mean({0.1, 0.0, -0.1});
  occupied.set_scatter(Eigen::Matrix3d::Identity() * 0.01);
  occupied.class_points = {6, 0, 0};
  NdtCell carved;  // a free cell (export_free_cells): no points, negative log-odds
  carved.log_odds = -2.5f;
  NdtOmConfig config = base_config();
  NdtCell cell = occupied;
  fuse_cell(&cell, carved, config);
  EXPECT_EQ(cell.n, 0u);
  EXPECT_FLOAT_EQ(cell.log_odds, -1.5f);
  EXPECT_EQ(cell.class_points, (std::array<std::uint32_t, 3>{0, 0, 0}));
  config.drop_statistics_when_free = false;
  cell = occupied;
  fuse_cell(&cell, carved, config);
  EXPECT_EQ(cell.n, 6u);
  EXPECT_FLOAT_EQ(cell.log_odds, -1.5f);
  // Clamped as the builder clamps, after the sum.
  cell = occupied;
  NdtCell strong = occupied;
  strong.log_odds = 24.5f;
  fuse_cell(&cell, strong, config);
  EXPECT_EQ(cell.n, 12u);
  EXPECT_EQ(cell.class_points, (std::array<std::uint32_t, 3>{12, 0, 0}));
  EXPECT_FLOAT_EQ(cell.log_odds, static_cast<float>(config.occupancy.clamp));
}

// A builder writes cells whose last update was a hit after heavy carving: points, log-odds ≤ 0.
// Fusing two such cells is fusing hits: the statistics stay, as in the builder.
TEST(MapMerge, CellsOfPointsAtLogOddsBelowZeroKeepTheirStatisticsAsAfterHits) {
  const NdtOmConfig config = base_config();
  NdtCell a, b;
  a.n = 2, a.log_odds = -2.8f, a.class_points = {2, 0, 0};
  b.n = 3, b.log_odds = -3.6f, b.class_points = {0, 3, 0};
  fuse_cell(&a, b, config);
  EXPECT_EQ(a.n, 5u);
  EXPECT_EQ(a.class_points, (std::array<std::uint32_t, 3>{2, 3, 0}));
  EXPECT_FLOAT_EQ(a.log_odds, -6.4f);
}

TEST(MapMerge, CellsLeftWithoutPointsAreWrittenOnlyWithExportFreeCells) {
  Submap a, b;
  a.key = b.key = TileKey{0, 0, 0};
  a.keys = {{1, 1, 1}, {2, 2, 2}};
  a.cells.resize(2);
  a.cells[0].n = 5, a.cells[0].log_odds = 0.5f;
  a.cells[1].n = 5, a.cells[1].log_odds = 2.0f;
  b.keys = {{1, 1, 1}, {3, 3, 3}};
  b.cells.resize(2);
  b.cells[0].log_odds = -1.0f;  // carves cell (1, 1, 1) of A to -0.5
  b.cells[1].log_odds = -0.7f;  // a free cell of B only
  NdtOmConfig config = base_config();
  Submap m = merge_submaps(a.key, {a, b}, config);
  ASSERT_EQ(m.keys.size(), 1u);
  EXPECT_EQ(m.keys[0], (CellKey{2, 2, 2}));
  config.export_free_cells = true;
  m = merge_submaps(a.key, {a, b}, config);
  ASSERT_EQ(m.keys.size(), 3u);
  EXPECT_EQ(m.keys[0], (CellKey{1, 1, 1}));
  EXPECT_EQ(m.cells[0].n, 0u);
  EXPECT_FLOAT_EQ(m.cells[0].log_odds, -0.5f);
  EXPECT_FLOAT_EQ(m.cells[2].log_odds, -0.7f);
}

}  // namespace
}  // namespace steadymap
