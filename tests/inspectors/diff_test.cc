// steadymap diff: known answers on synthetic maps (self-diff, baseline vs static, incomparable maps).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/sample_archive.h"
#include "io_test_maps.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/diff.h"
#include "steadymap/inspectors/inspect.h"
#include "test_util.h"

namespace steadymap {
namespace {

using testing::StreetMaps;

TEST(Diff, ArchiveWithItselfHasNoDifferences) {
  const auto dir = test::scratch_dir("diff_self");
  const testing::SampleArchive sample = testing::make_sample_archive();
  const std::string path = (dir / "sample.h5").string();
  write_archive(path, sample.metadata, sample.submaps);
  const DiffResult r = diff_archives(path, path);
  EXPECT_TRUE(r.identical());
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.total.only_a, 0u);
  EXPECT_EQ(r.total.only_b, 0u);
  EXPECT_EQ(r.total.common, 320u);
  EXPECT_EQ(r.total.common_changed, 0u);
  EXPECT_EQ(r.total.mean_shift_max, 0.0);
  EXPECT_EQ(r.total.bhattacharyya_max, 0.0);
  EXPECT_GT(r.total.gaussian_both, 0u);
  EXPECT_EQ(r.total.missing_in_b, (std::array<std::uint64_t, 3>{0, 0, 0}));
  EXPECT_EQ(r.submaps.size(), 4u);
  EXPECT_NE(diff_to_json(r).find("\"identical\": true"), std::string::npos);
  EXPECT_NE(diff_to_text(r).find("maps are identical"), std::string::npos);
}

TEST(Diff, BaselineVsStaticReportsTheRemovedSemiStaticContent) {
  const auto dir = test::scratch_dir("diff_baseline_static");
  const StreetMaps s = testing::make_street_maps();
  const std::string baseline = (dir / "baseline.h5").string(), static_map = (dir / "static.h5").string();
  testing::write_baseline_map(baseline, s);
  testing::write_static_map(static_map, s);
  const DiffResult r = diff_archives(baseline, static_map);
  EXPECT_FALSE(r.identical());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("map classes differ: S,E,D in A, S in B"), std::string::npos);
  EXPECT_EQ(r.total.only_a, s.car_keys.size());
  EXPECT_EQ(r.total.only_b, 0u);
  EXPECT_EQ(r.total.common, s.static_keys.size() + s.mixed_keys.size());
  EXPECT_EQ(r.total.common_changed, s.mixed_keys.size());
  // What the static map lacks is exactly the semi-static content of the baseline: all of it.
  EXPECT_EQ(r.total.missing_in_b, (std::array<std::uint64_t, 3>{0, s.car_points + s.mixed_e_points, 0}));
  EXPECT_EQ(r.total.points_a, (std::array<std::uint64_t, 3>{s.static_points, s.car_points + s.mixed_e_points, 0}));
  EXPECT_DOUBLE_EQ(r.total.share_missing_in_b(1), 1.0);
  EXPECT_DOUBLE_EQ(r.total.share_missing_in_b(0), 0.0);
  EXPECT_EQ(r.total.missing_in_a, (std::array<std::uint64_t, 3>{0, 0, 0}));
  // The mixed cells moved their mean and changed their Gaussian; identical cells did not.
  EXPECT_EQ(r.total.mean_shift_count, r.total.common);
  EXPECT_GT(r.total.mean_shift_max, 0.0);
  EXPECT_GT(r.total.bhattacharyya_max, 0.0);
  // Per-submap tallies add up to the total and cover both tiles.
  ASSERT_EQ(r.submaps.size(), 2u);
  EXPECT_EQ(r.submaps[0].counts.only_a + r.submaps[1].counts.only_a, r.total.only_a);
  // The other way round, the cars are content the static map is missing.
  const DiffResult back = diff_archives(static_map, baseline);
  EXPECT_EQ(back.total.only_b, s.car_keys.size());
  EXPECT_EQ(back.total.missing_in_a[1], s.car_points + s.mixed_e_points);
}

TEST(Diff, OccupancyChangesAreCounted) {
  const auto dir = test::scratch_dir("diff_occupancy");
  const StreetMaps s = testing::make_street_maps();
  std::vector<NdtCell> changed = s.static_cells;
  changed[0].log_odds = -1.0f;   // occupied → free
  changed[1].log_odds += 2.0f;   // more occupied
  const ArchiveMetadata m = testing::test_metadata(ClassSet::static_only());
  testing::write_cells((dir / "a.h5").string(), m, s.static_keys, s.static_cells);
  testing::write_cells((dir / "b.h5").string(), m, s.static_keys, changed);
  const DiffResult r = diff_archives((dir / "a.h5").string(), (dir / "b.h5").string());
  EXPECT_EQ(r.total.common_changed, 2u);
  EXPECT_EQ(r.total.became_free, 1u);
  EXPECT_EQ(r.total.became_occupied, 0u);
  const double d0 = -1.0 - double(s.static_cells[0].log_odds);
  EXPECT_NEAR(r.total.log_odds_change_sum, d0 + 2.0, 1e-5);
  EXPECT_NEAR(r.total.log_odds_abs_change_sum, std::abs(d0) + 2.0, 1e-5);
  EXPECT_EQ(r.total.mean_shift_max, 0.0);
}

TEST(Diff, IncomparableArchivesAreTheDocumentedError) {
  const auto dir = test::scratch_dir("diff_incomparable");
  const StreetMaps s = testing::make_street_maps();
  ArchiveMetadata m = testing::test_metadata(ClassSet::static_only());
  testing::write_cells((dir / "a.h5").string(), m, s.static_keys, s.static_cells);
  ArchiveMetadata coarse = m;
  coarse.voxel_size = 0.5;
  testing::write_cells((dir / "voxel.h5").string(), coarse, s.static_keys, s.static_cells);
  ArchiveMetadata elsewhere = m;
  elsewhere.georeference.origin_ned.x() += 5.0;
  testing::write_cells((dir / "origin.h5").string(), elsewhere, s.static_keys, s.static_cells);
  const auto message = [&](const std::string& b) {
    try {
      diff_archives((dir / "a.h5").string(), (dir / b).string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string voxel = message("voxel.h5");
  EXPECT_NE(voxel.find("voxel.h5: /parameters@voxel_size: not comparable with"), std::string::npos) << voxel;
  EXPECT_NE(voxel.find("voxel size 0.6 m in A, 0.5 m in B"), std::string::npos) << voxel;
  const std::string origin = message("origin.h5");
  EXPECT_NE(origin.find("/frame@origin_northing_easting_down: not comparable"), std::string::npos) << origin;
  // Different sources only warn.
  ArchiveMetadata other_day = m;
  other_day.sources[0].name = "2019-01-16-13-09-37-radar-oxford-10k";
  testing::write_cells((dir / "day.h5").string(), other_day, s.static_keys, s.static_cells);
  const DiffResult r = diff_archives((dir / "a.h5").string(), (dir / "day.h5").string());
  EXPECT_TRUE(r.identical());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("different traversals"), std::string::npos);
}

TEST(Diff, BhattacharyyaDistanceKnownAnswers) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_NEAR(bhattacharyya_distance(zero, I, zero, I), 0.0, 1e-12);
  // Equal covariances σ² I: Δ² / (8 σ²).
  EXPECT_NEAR(bhattacharyya_distance(zero, 0.25 * I, Eigen::Vector3d(1, 0, 0), 0.25 * I), 1.0 / (8 * 0.25), 1e-12);
  // Equal means, Σb = diag(4, 1, 1): ½ ln(2.5 / √4).
  const Eigen::Matrix3d b = Eigen::Vector3d(4, 1, 1).asDiagonal();
  EXPECT_NEAR(bhattacharyya_distance(zero, I, zero, b), 0.5 * std::log(2.5 / 2.0), 1e-12);
  EXPECT_NEAR(bhattacharyya_distance(zero, b, zero, I), 0.5 * std::log(2.5 / 2.0), 1e-12);
}

TEST(Inspect, HistogramClassCountsAndBytesOnDisk) {
  EXPECT_EQ(occupancy_bin(0.0f), 5);
  EXPECT_EQ(occupancy_bin(-20.0f), 0);
  EXPECT_EQ(occupancy_bin(20.0f), 9);
  EXPECT_EQ(occupancy_bin(static_cast<float>(std::log(0.25 / 0.75))), 2);
  const auto dir = test::scratch_dir("inspect_street");
  const StreetMaps s = testing::make_street_maps();
  const std::string path = (dir / "baseline.h5").string();
  testing::write_baseline_map(path, s);
  const ArchiveSummary summary = summarize_archive(path, true);
  const std::uint64_t cells = s.static_keys.size() + s.car_keys.size() + s.mixed_keys.size();
  EXPECT_EQ(summary.totals.cells, cells);
  EXPECT_EQ(summary.totals.cells_with_points, cells);
  EXPECT_EQ(summary.totals.occupied_cells, cells);
  EXPECT_EQ(summary.totals.class_points, (std::array<std::uint64_t, 3>{s.static_points, s.car_points + s.mixed_e_points, 0}));
  std::uint64_t in_histogram = 0;
  for (int b = 0; b < kOccupancyBins; ++b) in_histogram += summary.totals.occupancy_histogram[b];
  EXPECT_EQ(in_histogram, cells);
  // Every cell has >= 5 points, so log-odds >= 5 · 0.405 and p >= 0.88: the top two bins.
  EXPECT_EQ(summary.totals.occupancy_histogram[8] + summary.totals.occupancy_histogram[9], cells);
  ASSERT_EQ(summary.submaps.size(), 2u);
  EXPECT_GT(summary.submaps[0].totals.storage_bytes, 0u);
  EXPECT_EQ(summary.totals.storage_bytes, summary.submaps[0].totals.storage_bytes + summary.submaps[1].totals.storage_bytes);
  EXPECT_LT(summary.totals.storage_bytes, summary.file_bytes);
  EXPECT_NE(summary_to_text(summary).find("occupancy p      0.0:0"), std::string::npos);
}

}  // namespace
}  // namespace steadymap
