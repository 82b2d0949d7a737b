// Whether a traversal belongs to the map: the share of its positions on the map's submaps
// (count_on_map), the share of a scan's points that match the map at a pose (match_points, on a
// hand-built map: walls match, ground is left out, free cells and cells without a Gaussian do not
// match), the median over the scans, and the `quality:` keys of the localize config.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/localizer/ndt_map_view.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/localize_job.h"

namespace steadymap {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

SubmapInfo tile(int a, int b, std::uint64_t cells) {
  SubmapInfo s;
  s.key = {a, b, 0};
  s.bounds_min = {200.0 * a, 200.0 * b, -10.0};
  s.bounds_max = {200.0 * (a + 1), 200.0 * (b + 1), 10.0};
  s.cell_count = cells;
  return s;
}

TEST(OnMap, CountsThePositionsWithinTheMarginOfASubmapThatHoldsCells) {
  // Tile (0, 0) holds cells, tile (1, 0) none (it does not count as map).
  const std::vector<SubmapInfo> index{tile(0, 0, 120), tile(1, 0, 0)};
  const std::vector<Eigen::Vector2d> positions{
      {100.0, 100.0},   // inside
      {-20.0, 100.0},   // 20 m before the tile: within the margin
      {-40.0, 100.0},   // 40 m before it: outside
      {300.0, 100.0},   // in the empty tile, 100 m from the one with cells
      {221.0, 221.0},   // 21 m from the corner in x and y: 29.7 m, within the margin
      {kNan, 100.0},    // not a position: not on the map
      {5000.0, -3000.0}};  // kilometres away (another UTM origin)
  const OnMapCount c = count_on_map(index, positions, 30.0);
  EXPECT_EQ(c.positions, 7u);
  EXPECT_EQ(c.on_map, 3u);
  EXPECT_DOUBLE_EQ(c.share(), 3.0 / 7.0);
  EXPECT_EQ(count_on_map(index, positions, 0.0).on_map, 1u);    // the tile's own extent only
  EXPECT_EQ(count_on_map(index, positions, 100.0).on_map, 5u);  // also (-40, 100) and the empty tile's
  EXPECT_EQ(count_on_map({}, positions, 30.0).on_map, 0u);      // a map without submaps
  EXPECT_DOUBLE_EQ(count_on_map(index, {}, 30.0).share(), 0.0);
}

TEST(OnMap, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median_of({}), 0.0);
  EXPECT_DOUBLE_EQ(median_of({0.3}), 0.3);
  EXPECT_DOUBLE_EQ(median_of({0.9, 0.1, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(median_of({0.9, 0.1, 0.5, 0.2}), 0.35);
}

/// A cell with n points, mean at its centre and covariance diag(var) (scatter = (n − 1)·Σ).
NdtCell cell(std::uint32_t n, float log_odds, const Eigen::Vector3d& var) {
  NdtCell c;
  c.n = n;
  c.log_odds = log_odds;
  c.set_mean(Eigen::Vector3d::Zero());
  c.set_scatter(Eigen::Matrix3d(var.asDiagonal()) * (n - 1.0));
  c.class_points = {n, 0, 0};
  return c;
}

/// One submap at voxel 0.6 m: W (10, 10, 0) a wall (occupied, Σ = diag(0.0004, 0.04, 0.04) m²:
/// thin along x), G (10, 20, 0) ground (occupied, thin along z), F (20, 10, 0) with points but
/// free, C (30, 10, 0) occupied with 3 points (too few for a Gaussian).
std::shared_ptr<NdtMapView> hand_built_map() {
  auto map = std::make_shared<NdtMap>();
  Submap s;
  s.key = {0, 0, 0};
  s.keys = {{10, 10, 0}, {10, 20, 0}, {20, 10, 0}, {30, 10, 0}};
  s.cells = {cell(10, 1.0f, {0.0004, 0.04, 0.04}), cell(10, 1.0f, {0.04, 0.04, 0.0004}),
             cell(10, -1.0f, {0.0004, 0.04, 0.04}), cell(3, 1.0f, {0.0004, 0.04, 0.04})};
  map->submaps.push_back(s);
  map->normalize();
  auto view = std::make_shared<NdtMapView>(std::shared_ptr<const NdtMap>(map));
  view->prepare(Eigen::AlignedBox2d(Eigen::Vector2d(6.0, 6.0), Eigen::Vector2d(6.0, 6.0)));
  return view;
}

TEST(MatchPoints, APointMatchesAWallGaussianOfItsCellOrAFaceNeighbourWithinTheGate) {
  const std::shared_ptr<NdtMapView> map = hand_built_map();
  const Eigen::Vector3d w(6.3, 6.3, 0.3), g(6.3, 12.3, 0.3);  // the centres (and means) of W and G
  const std::vector<Eigen::Vector3d> world{
      w,                                // l = 0: a match
      w + Eigen::Vector3d(0.08, 0, 0),  // in W, 0.08 m off the wall: l = 0.0064 / (0.0004 + 0.01) = 0.62
      w + Eigen::Vector3d(0.25, 0, 0),  // in W, 0.25 m off it: l = 6.0 (a match); without the tolerance 156
      w + Eigen::Vector3d(0, 0.45, 0),  // in cell (10, 11, 0), without a Gaussian; W is its face neighbour, l = 4.05
      g,                                // on the ground: flat, left out
      g + Eigen::Vector3d(0, 0, 0.5),   // 0.5 m below the ground (z down), in (10, 20, 1): G beside it, l = 24, no match
      {12.3, 6.3, 0.3},                 // in F: free, not part of the map
      {18.3, 6.3, 0.3},                 // in C: too few points for a Gaussian
      {kNan, 0.0, 0.0},                 // not a point: left out
      {1006.3, 6.3, 0.3}};              // a kilometre away: no map there
  // The vehicle at (5, −2), turned by 90°: the points are given in its frame.
  Eigen::Isometry3d T_world_vehicle = Eigen::Isometry3d::Identity();
  T_world_vehicle.translate(Eigen::Vector3d(5.0, -2.0, 0.0));
  T_world_vehicle.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  std::vector<Eigen::Vector3f> vehicle;
  for (const Eigen::Vector3d& p : world) vehicle.push_back((T_world_vehicle.inverse() * p).cast<float>());

  PointMatchParams params;  // gate 9, tolerance 0.1 m
  params.max_points = 0;
  const PointMatch m = match_points(*map, T_world_vehicle, vehicle, params);
  EXPECT_EQ(m.points, 9u);
  EXPECT_EQ(m.flat, 1u);
  EXPECT_EQ(m.matched, 4u);
  EXPECT_DOUBLE_EQ(m.fraction(), 4.0 / 8.0);
  params.tolerance = 0.0;  // the wall's own 2 cm: 0.08 m off (l = 16) and 0.25 m off no longer match
  EXPECT_EQ(match_points(*map, T_world_vehicle, vehicle, params).matched, 2u);
  params.tolerance = 0.1;
  params.max_mahalanobis = 5.0;  // the 0.25 m point (l = 6.0) is outside this gate, the neighbour's (4.05) inside
  EXPECT_EQ(match_points(*map, T_world_vehicle, vehicle, params).matched, 3u);
  params.max_mahalanobis = 9.0;
  // At the wrong pose (1 m off in x) nothing matches, not even the ground.
  const Eigen::Isometry3d off = Eigen::Translation3d(1.0, 0.0, 0.0) * T_world_vehicle;
  const PointMatch wrong = match_points(*map, off, vehicle, params);
  EXPECT_EQ(wrong.matched, 0u);
  EXPECT_EQ(wrong.flat, 0u);
  // At most 4 of the 10 points: every ⌈10 / 4⌉ = 3rd, i.e. points 0, 3, 6 and 9 (two matches).
  params.max_points = 4;
  const PointMatch sub = match_points(*map, T_world_vehicle, vehicle, params);
  EXPECT_EQ(sub.points, 4u);
  EXPECT_EQ(sub.matched, 2u);
  EXPECT_EQ(match_points(*map, T_world_vehicle, {}, params).points, 0u);
  EXPECT_DOUBLE_EQ(match_points(*map, T_world_vehicle, {}, params).fraction(), 0.0);
}

std::string error_of(const std::string& yaml) {
  try {
    parse_localize_config(yaml, "loc.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LocalizeQualityConfig, ReadsValidatesAndDumpsTheQualitySection) {
  const LocalizeConfig c = parse_localize_config(
      "quality:\n  min_match_fraction: 0.7\n  on_map_margin: 10\nlocalizer:\n  seed: 3\n", "loc.yaml");
  EXPECT_DOUBLE_EQ(c.quality.min_match_fraction, 0.7);
  EXPECT_DOUBLE_EQ(c.quality.on_map_margin, 10.0);
  EXPECT_DOUBLE_EQ(c.quality.min_on_map_share, LocalizeQualityConfig{}.min_on_map_share);
  EXPECT_EQ(c.mcl.seed, 3u);
  EXPECT_EQ(error_of("quality:\n  min_match_fraction: 1.5\n"),
            "loc.yaml: quality.min_match_fraction (line 2): expected a value in [0, 1], found 1.5");
  EXPECT_EQ(error_of("quality:\n  on_map_margin: -1\n"),
            "loc.yaml: quality.on_map_margin (line 2): expected a value in [0, 1e+06], found -1");
  EXPECT_EQ(error_of("quality:\n  point_max_mahalanobis: 0\n"),
            "loc.yaml: quality.point_max_mahalanobis (line 2): expected a positive value, found 0");
  EXPECT_EQ(error_of("quality:\n  min_match: 0.5\n"), "loc.yaml: quality.min_match (line 2): unknown key");
  EXPECT_EQ(error_of("quality: 3\n"), "loc.yaml: quality (line 1): expected a map of keys, found '3'");
  const std::string text = dump_localize_config_yaml(c);
  EXPECT_NE(text.find("\nquality:"), std::string::npos) << text;
  EXPECT_NE(text.find("  min_match_fraction: 0.7"), std::string::npos) << text;
  EXPECT_EQ(parse_localize_config(text, "dump").quality.min_match_fraction, 0.7);
}

}  // namespace
}  // namespace steadymap
