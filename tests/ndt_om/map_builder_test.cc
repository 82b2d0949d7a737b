// MapBuilder, the one build path: streaming finished submaps to a sink gives the map a builder
// holding everything gives, and a snapshot restored into a new builder continues to the same map.
#include "steadymap/ndt_om/map_builder.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "ndt_om/synthetic_scene.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/archive.h"

namespace steadymap {
namespace {

/// A 300 m street between two walls, driven along x every 3 m; 20 m submaps and 40 m rays, so that
/// the submaps behind the vehicle are final long before the end.
struct Street {
  std::vector<test::Box> boxes{{{0, 6, -1}, {300, 7, 4}}, {{0, -7, -1}, {300, -6, 4}}, {{0, -7, -1.2}, {300, 7, -1}}};
  std::vector<Eigen::Vector3d> origins;
  Street() {
    for (double x = 10; x <= 290; x += 3) origins.emplace_back(x, 0.0, 0.5);
  }
  MapScan scan(std::size_t k) const { return test::cast_scan(boxes, origins[k], -M_PI, M_PI, 120, -0.4, 0.3, 6); }
  static NdtOmConfig config() {
    NdtOmConfig c = test::base_config();
    c.tiling.size = Eigen::Vector3d(20, 20, 20);
    c.occupancy.max_ray_length = 40.0;
    return c;
  }
};

std::map<TileKey, Submap> by_key(const std::vector<Submap>& submaps) {
  std::map<TileKey, Submap> out;
  for (const Submap& s : submaps) out.emplace(s.key, s);
  return out;
}

void expect_same(const std::map<TileKey, Submap>& a, const std::map<TileKey, Submap>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [key, s] : a) {
    ASSERT_TRUE(b.count(key)) << submap_group_name(key);
    const Submap& t = b.at(key);
    ASSERT_EQ(s.keys, t.keys) << submap_group_name(key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) ASSERT_EQ(s.cells[i], t.cells[i]) << submap_group_name(key) << " cell " << i;
  }
}

TEST(MapBuilder, StreamingGivesTheMapAWholeBuildGives) {
  const Street street;
  MapBuilder whole(Street::config());
  for (std::size_t k = 0; k < street.origins.size(); ++k) whole.insert(street.scan(k));
  const NdtMap expected = whole.finish();
  ASSERT_GT(expected.submaps.size(), 10u);

  MapBuilder streaming(Street::config());
  std::vector<Submap> streamed;
  streaming.stream_finished_submaps(street.origins, [&](Submap s) { streamed.push_back(std::move(s)); });
  std::size_t at_half = 0;
  for (std::size_t k = 0; k < street.origins.size(); ++k) {
    streaming.insert(street.scan(k));
    if (k + 1 == street.origins.size() / 2) at_half = streamed.size();
  }
  const NdtMap rest = streaming.finish();
  EXPECT_TRUE(rest.submaps.empty());  // after the last scan every submap is final: all went to the sink
  // Halfway along the street the submaps of its first 130 m are final; the 20 m tiles of the 280 m drive: about a third.
  EXPECT_GT(at_half, expected.submaps.size() / 4) << "the submaps behind the vehicle are streamed while it drives";
  EXPECT_LT(at_half, expected.submaps.size() / 2);
  EXPECT_EQ(rest.metadata.voxel_size, Street::config().voxel_size);
  expect_same(by_key(streamed), by_key(expected.submaps));
}

TEST(MapBuilder, ASnapshotRestoredIntoANewBuilderContinuesToTheSameMap) {
  const Street street;
  const std::size_t n = street.origins.size(), half = n / 2;
  MapBuilder whole(Street::config());
  for (std::size_t k = 0; k < n; ++k) whole.insert(street.scan(k));
  const NdtMap expected = whole.finish();

  MapBuilder first(Street::config());
  for (std::size_t k = 0; k < half; ++k) first.insert(street.scan(k));
  const BuilderSnapshot snapshot = first.snapshot();
  EXPECT_EQ(snapshot.scans_inserted, half);
  MapBuilder resumed(Street::config());
  resumed.restore(snapshot);
  EXPECT_EQ(resumed.scans_inserted(), half);
  for (std::size_t k = half; k < n; ++k) resumed.insert(street.scan(k));
  expect_same(by_key(resumed.finish().submaps), by_key(expected.submaps));
}

TEST(MapBuilder, StreamingIsSetUpBeforeTheFirstScanAndHoldsEveryScan) {
  const Street street;
  MapBuilder late(Street::config());
  late.insert(street.scan(0));
  EXPECT_THROW(late.stream_finished_submaps(street.origins, [](Submap) {}), InputError);
  MapBuilder short_list(Street::config());
  short_list.stream_finished_submaps({street.origins[0]}, [](Submap) {});
  short_list.insert(street.scan(0));
  EXPECT_THROW(short_list.insert(street.scan(1)), InputError);  // more scans than origins given
}

}  // namespace
}  // namespace steadymap
