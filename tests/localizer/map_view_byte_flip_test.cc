// The localizer's loader on damaged maps: flipping any single byte of a small format-2
// archive gives an InputError from NdtMapView (open, or prepare loading every submap) or a view
// identical to the undamaged one; never a crash, a hang or a silently different map.
#include <gtest/gtest.h>

#include <cstring>

#include "formats/byte_flip.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/localizer/ndt_map_view.h"
#include "test_util.h"

namespace steadymap {
namespace {

const Eigen::AlignedBox2d kEverywhere(Eigen::Vector2d(-1e4, -1e4), Eigen::Vector2d(1e4, 1e4));

/// Everything the localizer sees of a map: the Gaussian (or nothing) at each of the map's cells, at
/// both levels, and the resident tiles.
struct ViewContent {
  std::vector<TileKey> tiles;
  std::size_t cells = 0, coarse_cells = 0;
  std::vector<std::array<float, 9>> gaussians;  ///< Per probe key: found flag, mean, 3 of the covariance.
  friend bool operator==(const ViewContent& a, const ViewContent& b) {
    return a.tiles == b.tiles && a.cells == b.cells && a.coarse_cells == b.coarse_cells && a.gaussians == b.gaussians;
  }
};

ViewContent content(const std::string& path, const std::vector<CellKey>& probes) {
  MapViewConfig config;
  config.load_radius = 1e5;
  NdtMapView view(path, config);
  view.prepare(kEverywhere);
  ViewContent c{view.resident_tiles(), view.resident_cells(), view.resident_coarse_cells(), {}};
  for (const CellKey& k : probes) {
    for (const MapGaussian* g : {view.find(k), view.find_coarse(k)}) {
      std::array<float, 9> v{};
      if (g) v = {1.0f, g->mean[0], g->mean[1], g->mean[2], g->cov[0], g->cov[1], g->cov[3], g->cov[5], g->cov[4]};
      c.gaussians.push_back(v);
    }
  }
  return c;
}

TEST(NdtMapView, EveryFlippedByteIsAnInputErrorOrChangesNothing) {
  const std::string seed = std::string(STEADYMAP_SOURCE_DIR) + "/tests/fuzz/corpus/archive/small_v2.h5";
  std::vector<CellKey> probes;
  const ArchiveReader reader(seed);
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    probes.insert(probes.end(), s.keys.begin(), s.keys.end());
  }
  const ViewContent original = content(seed, probes);
  ASSERT_GT(original.cells, 5u);
  const auto bytes = test::read_bytes(seed);
  const std::string path = (test::scratch_dir("map_view_flips") / "flipped.h5").string();
  std::size_t same = 0, refused = 0;
  testing::for_each_flip(bytes, path, testing::flip_offsets(bytes.size(), 20000, 0, 0), [&](std::size_t offset) {
    try {
      const bool identical = content(path, probes) == original;
      EXPECT_TRUE(identical) << "offset " << offset << ": a different map without an error";
      ++same;
    } catch (const InputError&) {
      ++refused;
    }
  });
  std::cout << bytes.size() << " flips: " << same << " leave the map as it was, " << refused << " refused (InputError)\n";
  EXPECT_GT(refused, bytes.size() / 2);
}

}  // namespace
}  // namespace steadymap
