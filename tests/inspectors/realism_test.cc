// The realism statistics against known answers: hand-built walls and boxes, the JS
// divergence of simple histograms, the shape of a line, a plane and a blob; then the real scans.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <utility>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/realism.h"
#include "steadymap/inspectors/realism_report.h"
#include "test_util.h"

namespace steadymap {
namespace {

using Points = std::vector<Eigen::Vector3f>;

/// A plane x = const (wall across the heading, `across`) or y = const (along it) on a 0.1 m grid
/// whose points sit at cell centres ±0.05 k, so each 0.6 m cell it covers holds 6 × 6 points.
/// u spans [u0, u1), z spans [z0, z1).
Points wall(bool across, double at, double u0, double u1, double z0, double z1) {
  Points p;
  for (double u = u0 + 0.05; u < u1; u += 0.1) {
    for (double z = z0 + 0.05; z < z1; z += 0.1) {
      p.push_back(across ? Eigen::Vector3f(float(at), float(u), float(z)) : Eigen::Vector3f(float(u), float(at), float(z)));
    }
  }
  return p;
}

void append(const Points& from, RealismClass c, Points* to, std::vector<RealismClass>* classes) {
  to->insert(to->end(), from.begin(), from.end());
  classes->insert(classes->end(), from.size(), c);
}

TEST(Realism, WallAlongTheHeadingGivesNoAlongTrackInformation) {
  const Eigen::Matrix2d info = along_track_information(wall(false, 5.1, -12, 12, -1.2, 3.0));
  ASSERT_GT(info(1, 1), 1000);
  EXPECT_LT(info(0, 0) / info(1, 1), 0.01);
}

TEST(Realism, WallAcrossTheHeadingGivesAllOfIt) {
  const Points w = wall(true, 8.1, -6, 6, -1.2, 3.0);
  const Eigen::Matrix2d info = along_track_information(w);
  EXPECT_NEAR(info(0, 0), double(w.size()), 1e-6);  // every cell planar, vertical, normal ±x
  EXPECT_LT(info(1, 1) / info(0, 0), 0.01);
}

TEST(Realism, KeptShareOfAStaticWallBesideABoxIsTheWallsShare) {
  // Static wall across the heading (x = 8.1): 10 × 5 cells of 36 points. Semi-static box: its rear
  // face across the heading (x = 5.1, 4 × 2 cells) and its two sides along it (y = ±1.25), in
  // other cells. Only faces across the heading add to I_xx, one per point: kept = 1800 / 2088.
  Points points;
  std::vector<RealismClass> classes;
  append(wall(true, 8.1, -3, 3, -1.2, 1.8), RealismClass::kStatic, &points, &classes);
  append(wall(true, 5.1, -1.2, 1.2, -1.2, 0), RealismClass::kSemiStatic, &points, &classes);
  append(wall(false, 1.25, 5.4, 7.2, -1.2, 0), RealismClass::kSemiStatic, &points, &classes);
  append(wall(false, -1.25, 5.4, 7.2, -1.2, 0), RealismClass::kSemiStatic, &points, &classes);
  const ScanRealism r = scan_realism(points, classes);
  EXPECT_EQ(r.points_in_range, 1800u + 288u + 2 * 216u);
  EXPECT_EQ(r.cells, 50u + 8u + 12u);
  EXPECT_NEAR(r.info_all(0, 0), 2088.0, 1e-6);
  EXPECT_NEAR(r.info_static(0, 0), 1800.0, 1e-6);
  EXPECT_NEAR(r.kept_share(), 1800.0 / 2088.0, 1e-9);
  EXPECT_NEAR(r.semi_static_share(), 720.0 / 2520.0, 1e-12);
  EXPECT_NEAR(r.along_across(), 2088.0 / 432.0, 1e-6);
}

TEST(Realism, StaticCellsAreRebuiltFromTheStaticPointsAlone) {
  // The static wall of 50 planar cells; semi-static points fill the cells of its half y < 0 as a
  // 6 × 6 × 6 grid (isotropic). Those mixed cells are not planar, so with all points only the
  // other half informs (900); the static points alone give all 1800: kept share 2.
  Points points;
  std::vector<RealismClass> classes;
  const Points w = wall(true, 8.1, -3, 3, -1.2, 1.8);
  append(w, RealismClass::kStatic, &points, &classes);
  Points fill;
  for (const Eigen::Vector3f& p : w) {
    for (int m = 0; m < 6 && p.y() < 0; ++m) fill.emplace_back(7.85f + 0.1f * float(m), p.y(), p.z());
  }
  append(fill, RealismClass::kSemiStatic, &points, &classes);
  const ScanRealism r = scan_realism(points, classes);
  EXPECT_EQ(fill.size(), 900u * 6);
  EXPECT_NEAR(r.info_static(0, 0), 1800.0, 1e-6);
  EXPECT_NEAR(r.info_all(0, 0), 900.0, 1e-6);
  EXPECT_NEAR(r.kept_share(), 2.0, 1e-9);
}

TEST(Realism, FrontageCountsBuildingPointsBesideTheSensorOnEachSide) {
  // A building front on the +y side (y = 8.1, x in [-6, 6), z in [-1.2, 0.6)): 120 × 18 = 2160
  // points of id 50, all in the band. A larger fence (id 51, 120 × 30 = 3600 points) on the −y side
  // and a building 25 m ahead (outside |x| < 20) do not count. With the default threshold (100
  // points on one side) the scan has a building beside it. Then 600 points on each side: a
  // threshold of 601 is not reached by either side alone, 600 is.
  const Points front = wall(false, 8.1, -6, 6, -1.2, 0.6), fence = wall(false, -6.1, -6, 6, -1.2, 1.8), ahead = wall(true, 25.1, -6, 6, -1.2, 0.6);
  Points points;
  std::vector<std::uint32_t> ids;
  for (const auto& [part, id] : {std::pair{&front, 50u}, std::pair{&fence, 51u}, std::pair{&ahead, 50u}}) {
    points.insert(points.end(), part->begin(), part->end());
    ids.insert(ids.end(), part->size(), id | (7u << 16));  // the instance bits are ignored
  }
  const ScanRealism r = scan_realism(points, {}, RealismConfig{}, ids);
  EXPECT_TRUE(r.has_ids);
  ASSERT_EQ(fence.size(), 120u * 30u);
  EXPECT_EQ(r.beside_points, 120u * 18u);  // the building's side, not the fence's
  EXPECT_TRUE(r.building_beside);
  EXPECT_FALSE(scan_realism(points, {}).building_beside);  // no ids, no frontage

  Points sides = wall(false, 8.1, -1.5, 1.5, -1.2, 0.8), right = wall(false, -8.1, -1.5, 1.5, -1.2, 0.8);
  sides.insert(sides.end(), right.begin(), right.end());  // 30 × 20 = 600 points on each side
  RealismConfig c;
  c.beside_min_points = 601;
  const ScanRealism split = scan_realism(sides, {}, c, std::vector<std::uint32_t>(sides.size(), 50u));
  EXPECT_EQ(split.beside_points, 600u);
  EXPECT_FALSE(split.building_beside);
  c.beside_min_points = 600;
  EXPECT_TRUE(scan_realism(sides, {}, c, std::vector<std::uint32_t>(sides.size(), 50u)).building_beside);
  EXPECT_THROW(scan_realism(sides, {}, c, {50u}), std::invalid_argument);
}

TEST(Realism, AlongTrackInformationBySemanticId) {
  // The scene of KeptShareOfAStaticWallBesideABoxIsTheWallsShare with ids: the wall building (50),
  // the box a car (10, instance bits set). I_xx splits into 1800 (50) and 288 (10, its rear; its
  // sides add 0 along the heading); the parts add up to I_xx.
  Points points;
  std::vector<std::uint32_t> ids;
  const auto add = [&](const Points& part, std::uint32_t id) {
    points.insert(points.end(), part.begin(), part.end());
    ids.insert(ids.end(), part.size(), id);
  };
  add(wall(true, 8.1, -3, 3, -1.2, 1.8), 50);
  add(wall(true, 5.1, -1.2, 1.2, -1.2, 0), 10 | (3u << 16));
  add(wall(false, 1.25, 5.4, 7.2, -1.2, 0), 10);
  add(wall(false, -1.25, 5.4, 7.2, -1.2, 0), 10);
  const ScanRealism r = scan_realism(points, {}, RealismConfig{}, ids);
  ASSERT_EQ(r.info_xx_by_id.size(), 2u);
  EXPECT_EQ(r.info_xx_by_id[0].first, 10u);
  EXPECT_NEAR(r.info_xx_by_id[0].second, 288.0, 1e-6);
  EXPECT_EQ(r.info_xx_by_id[1].first, 50u);
  EXPECT_NEAR(r.info_xx_by_id[1].second, 1800.0, 1e-6);
  EXPECT_NEAR(r.info_xx_by_id[0].second + r.info_xx_by_id[1].second, r.info_all(0, 0), 1e-6);
  EXPECT_TRUE(scan_realism(points, {}).info_xx_by_id.empty());  // no ids

  // One cell of 36 points across the heading: its majority id takes all of it, a tie the smaller id.
  const Points cell = wall(true, 8.1, 0, 0.6, 0, 0.6);
  ASSERT_EQ(cell.size(), 36u);
  std::vector<std::uint32_t> mixed(36, 51);
  std::fill(mixed.begin(), mixed.begin() + 20, 70);
  const auto only = [&](std::uint32_t id) {
    const ScanRealism s = scan_realism(cell, {}, RealismConfig{}, mixed);
    return s.info_xx_by_id.size() == 1 && s.info_xx_by_id[0].first == id && std::abs(s.info_xx_by_id[0].second - 36.0) < 1e-6;
  };
  EXPECT_TRUE(only(70u));
  std::fill(mixed.begin(), mixed.begin() + 18, 70);
  std::fill(mixed.begin() + 18, mixed.end(), 51);
  EXPECT_TRUE(only(51u));  // 18 : 18, the smaller id
}

TEST(Realism, RangeFilterAndHistogram) {
  Points p = {{1.5f, 0, 0}, {2.5f, 0, 0}, {0, -10.2f, 0}, {0, 0, 99.9f}, {100.5f, 0, 0}, {0, 3, 4}};  // ranges 1.5 2.5 10.2 99.9 100.5 5
  const ScanRealism r = scan_realism(p, {});
  EXPECT_EQ(r.points, 6u);
  EXPECT_EQ(r.points_in_range, 4u);
  ASSERT_EQ(r.range_counts.size(), 98u);
  EXPECT_EQ(r.range_counts[0], 1);   // 2.5 m
  EXPECT_EQ(r.range_counts[3], 1);   // 5 m
  EXPECT_EQ(r.range_counts[8], 1);   // 10.2 m
  EXPECT_EQ(r.range_counts[97], 1);  // 99.9 m
  EXPECT_FALSE(r.has_classes);
  EXPECT_TRUE(std::isnan(r.kept_share()));
  EXPECT_TRUE(std::isnan(r.along_across()));  // no planar cell
}

TEST(Realism, JsDivergenceKnownAnswers) {
  EXPECT_EQ(js_divergence_bits({1, 2, 3}, {2, 4, 6}), 0.0);
  EXPECT_DOUBLE_EQ(js_divergence_bits({1, 1, 0, 0}, {0, 0, 5, 1}), 1.0);
  // p = (1, 0), q = (½, ½), m = (¾, ¼): ½·log2(4/3) + ½·(½·log2(2/3) + ½·log2 2) = 0.311278124459133
  EXPECT_NEAR(js_divergence_bits({2, 0}, {3, 3}), 0.311278124459133, 1e-12);
  EXPECT_NEAR(js_divergence_bits({3, 3}, {2, 0}), 0.311278124459133, 1e-12);
  EXPECT_THROW(js_divergence_bits({1}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(js_divergence_bits({0, 0}, {1, 2}), std::invalid_argument);
}

TEST(Realism, CellShapeOfALineAPlaneAndABlob) {
  std::vector<Eigen::Vector3d> line, plane, blob;
  for (int i = 0; i < 20; ++i) line.emplace_back(0.1 + 0.02 * i, 0.2 + 0.01 * i, 0.3 - 0.005 * i);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) plane.emplace_back(0.05 + 0.1 * i, 0.3, 0.05 + 0.1 * j);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) blob.emplace_back(0.1 * i, 0.1 * j, 0.1 * k);
  const CellShape l = cell_shape(line), p = cell_shape(plane), b = cell_shape(blob);
  ASSERT_TRUE(l.valid && p.valid && b.valid);
  EXPECT_NEAR(l.linearity, 1.0, 1e-9);
  EXPECT_NEAR(p.planarity, 1.0, 1e-9);
  EXPECT_NEAR(std::abs(p.normal.y()), 1.0, 1e-9);
  EXPECT_NEAR(b.scattering, 1.0, 1e-9);
  for (const CellShape* s : {&l, &p, &b}) EXPECT_NEAR(s->linearity + s->planarity + s->scattering, 1.0, 1e-12);
  EXPECT_FALSE(cell_shape({Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3)}).valid);
}

TEST(Realism, ShapeHistogramsCountCells) {
  const ScanRealism r = scan_realism(wall(true, 8.1, -3, 3, -1.2, 1.8), {});
  ASSERT_EQ(r.planarity_counts.size(), 20u);
  EXPECT_EQ(r.cells, 50u);
  EXPECT_EQ(r.planarity_counts[19], 50);   // planarity 1 → last bin
  EXPECT_EQ(r.linearity_counts[0], 50);    // linearity 0
  EXPECT_EQ(r.scattering_counts[0], 50);
  EXPECT_EQ(r.planar_vertical_cells, 50u);
}

TEST(Realism, PercentileIsNumpysLinearOne) {
  EXPECT_NEAR(percentile_of_finite({4, 1, NAN, 3, 2}, 10), 1.3, 1e-12);
  EXPECT_NEAR(percentile_of_finite({4, 1, 3, 2}, 50), 2.5, 1e-12);
  EXPECT_TRUE(std::isnan(percentile_of_finite({NAN}, 50)));
}

TEST(Realism, SemanticKittiClasses) {
  EXPECT_EQ(realism_class_of_label(40), RealismClass::kStatic);
  EXPECT_EQ(realism_class_of_label(99 | (7u << 16)), RealismClass::kStatic);
  EXPECT_EQ(realism_class_of_label(10), RealismClass::kSemiStatic);
  EXPECT_EQ(realism_class_of_label(32), RealismClass::kSemiStatic);
  EXPECT_EQ(realism_class_of_label(252), RealismClass::kDynamic);
  EXPECT_EQ(realism_class_of_label(0), RealismClass::kUnlabelled);
  EXPECT_EQ(realism_class_of_label(1), RealismClass::kUnlabelled);
}

/// The statistics of scan k of a real data set.
ScanRealism real_scan(const RealismDataSet& set, std::size_t k) {
  Points points;
  std::vector<RealismClass> classes;
  read_realism_scan(set, k, &points, &classes);
  return scan_realism(points, classes);
}

TEST(RealismReal, SemanticKittiScansKeepMostAlongTrackInformation) {
  // Measured 0.72–0.94 per scan on real labelled residential scans, these among them.
  int n = 0;
  for (const char* folder : {"semantickitti/spvnas_sample", "semantickitti/ssc_seq08_loop_pair"}) {
    const RealismDataSet set = open_realism_data_set(test::shared_data(folder).string());
    EXPECT_EQ(set.layout, "semantickitti");
    EXPECT_EQ(set.class_source, "labels");
    for (std::size_t k = 0; k < set.scan_paths.size(); ++k, ++n) {
      const ScanRealism r = real_scan(set, k);
      std::printf("%s %s: kept share %.4f, along/across %.4f, semi-static %.4f\n", folder,
                  std::filesystem::path(set.scan_paths[k]).filename().c_str(), r.kept_share(), r.along_across(), r.semi_static_share());
      EXPECT_GE(r.kept_share(), 0.6);
      EXPECT_LE(r.kept_share(), 1.0);
      EXPECT_GT(r.semi_static_share(), 0.002);  // cars 0.4–3.5 %
      EXPECT_LT(r.semi_static_share(), 0.05);
    }
  }
  EXPECT_EQ(n, 3);
}

TEST(RealismReal, RobotCarSampleHasARangeHistogramAndAFiniteRatio) {
  const RealismDataSet set = open_realism_data_set(test::shared_data("oxford_radar_robotcar_2019-01-10-14-36-48-partial").string());
  EXPECT_EQ(set.layout, "robotcar");
  EXPECT_EQ(set.class_source, "none");
  ASSERT_EQ(set.scan_paths.size(), 65u);
  const ScanRealism r = real_scan(set, 0);
  double in_histogram = 0;
  for (double c : r.range_counts) in_histogram += c;
  EXPECT_GT(r.points_in_range, 15000u);
  EXPECT_EQ(in_histogram, double(r.points_in_range));
  EXPECT_TRUE(std::isfinite(r.along_across()));
  EXPECT_GT(r.along_across(), 0);
  EXPECT_TRUE(std::isnan(r.kept_share()));
}

TEST(RealismReal, LowScansAreThoseUnderTheThreshold) {
  // The KITTI pair keeps 0.948 and 0.934 (RESULTS §8): under 0.94 only the second is a low scan, and
  // the low sums by id are then its own parts; the sums over all scans are both scans' parts added.
  RealismOptions o;
  o.real_dirs = {test::shared_data("semantickitti/ssc_seq08_loop_pair").string()};
  o.config.low_kept_share = 0.94;
  const DataSetRealism d = realism_report(o).sets.at(0);
  ASSERT_EQ(d.scans.size(), 2u);
  ASSERT_GT(d.scans[0].kept_share(), 0.94);
  ASSERT_LT(d.scans[1].kept_share(), 0.94);
  EXPECT_EQ(d.low_scans, 1u);
  EXPECT_EQ(d.along_by_id_low, d.scans[1].info_xx_by_id);
  std::map<std::uint32_t, double> both;
  for (const ScanRealism& s : d.scans) {
    for (const auto& [id, v] : s.info_xx_by_id) both[id] += v;
  }
  EXPECT_EQ(d.along_by_id, (std::vector<std::pair<std::uint32_t, double>>(both.begin(), both.end())));
  EXPECT_EQ(d.kept_building_beside.scans, 2u);  // a residential street
}

TEST(RealismReal, ReportDoesNotDependOnTheThreadCount) {
  RealismOptions o;
  o.real_dirs = {test::shared_data("semantickitti/ssc_seq08_loop_pair").string()};
  o.sim_dirs = {test::shared_data("oxford_radar_robotcar_2019-01-10-14-36-48-partial").string()};  // as a stand-in
  o.sim_every = 5;
  o.threads = 1;
  const std::string one = realism_to_json(realism_report(o));
  o.threads = 2;
  EXPECT_EQ(realism_to_json(realism_report(o)), one);
  const RealismReport r = realism_report(o);
  ASSERT_EQ(r.sets.size(), 2u);
  EXPECT_EQ(r.sets[1].scans.size(), 13u);  // scans 0, 5, …, 60 of 65
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_GT(r.pairs[0].range, 0.01);  // KITTI (HDL-64, z up) against the HDL-32E: different
}

TEST(RealismInput, BadFoldersAreNamed) {
  const std::filesystem::path dir = test::scratch_dir("realism_input");
  auto message = [](const std::string& d) {
    try {
      open_realism_data_set(d);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message((dir / "missing").string()).find("missing: expected a folder"), std::string::npos);
  std::filesystem::create_directories(dir / "empty");
  EXPECT_NE(message((dir / "empty").string()).find("found none"), std::string::npos);
  std::filesystem::create_directories(dir / "trav/velodyne_left");
  EXPECT_NE(message((dir / "trav").string()).find("velodyne_left: expected scans"), std::string::npos);
  std::filesystem::create_directories(dir / "kitti");
  for (const char* name : {"a.bin", "b.bin", "a.label"}) test::write_bytes(dir / "kitti" / name, std::vector<char>(16, 0));
  EXPECT_NE(message((dir / "kitti").string()).find("expected 2 .label files named like the .bin scans, found 1"), std::string::npos);
  // Each .label file must hold one label per point of its scan (the converters' reader says so).
  std::filesystem::remove(dir / "kitti/b.bin");
  const RealismDataSet set = open_realism_data_set((dir / "kitti").string());
  Points points;
  std::vector<RealismClass> classes;
  EXPECT_THROW(read_realism_scan(set, 0, &points, &classes), InputError);  // 16 bytes = 4 labels for 1 point
}

}  // namespace
}  // namespace steadymap
