#pragma once
// A small archive with known content: several submaps (including negative tile keys), a few hundred
// cells, each built from explicit points so tests can recompute every statistic independently.
#include <random>
#include <vector>

#include "steadymap/formats/io/archive.h"

namespace steadymap::testing {

struct SampleArchive {
  ArchiveMetadata metadata;
  std::vector<Submap> submaps;
  std::vector<std::vector<Eigen::Vector3d>> points;  ///< points[s][i] of submaps[s].cells[i], flattened
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> cell_points;  ///< [submap][cell] -> points
};

inline SampleArchive make_sample_archive(unsigned seed = 7) {
  SampleArchive a;
  a.metadata.voxel_size = 0.6;
  a.metadata.map_classes = ClassSet::static_only();
  a.metadata.georeference.utm_zone = "30U";
  a.metadata.georeference.origin_ned = {5735848.358489, 620057.410348, -114.696263};
  a.metadata.georeference.origin_rpy = {0.034337, -0.018738, 0.047108};
  a.metadata.sources = {{"2019-01-10-11-46-21-radar-oxford-10k", 1547119582000000, 1547122001000000, 0xfedcba9876543210ull},
                        {"2019-01-16-13-09-37-radar-oxford-10k", 1547644178000000, 1547646500000000, 0}};
  a.metadata.extra["poses"] = "gt";
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.08);
  const Tiling& tiling = a.metadata.tiling;
  const TileKey tiles[] = {{0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 2, 0}};
  int cell_index = 0;
  for (const TileKey& t : tiles) {
    Submap s;
    s.key = t;
    std::vector<std::vector<Eigen::Vector3d>> per_cell;
    const Eigen::Vector3d lo = tiling.tile_min(t);
    for (int i = 0; i < 80; ++i, ++cell_index) {
      // Cells spread inside the tile; one cell per tile right at the lower border.
      const Eigen::Vector3d corner = lo + Eigen::Vector3d((i * 37) % 300, (i * 53) % 300, 10 + i % 20) * 0.6;
      const CellKey key = cell_key_of(corner + Eigen::Vector3d::Constant(0.3), 0.6);
      if (tiling.tile_of_cell(key, 0.6) != t) continue;
      bool duplicate = false;
      for (const CellKey& k : s.keys) duplicate |= (k == key);
      if (duplicate) continue;
      const Eigen::Vector3d centre = cell_center(key, 0.6);
      std::vector<Eigen::Vector3d> pts;
      PointBatch batch(centre);
      const int n = 3 + (cell_index % 17);
      for (int j = 0; j < n; ++j) {
        Eigen::Vector3d p = centre + Eigen::Vector3d(noise(rng), noise(rng), 0.3 * noise(rng));
        pts.push_back(p);
        batch.add(p);
      }
      NdtCell c;
      merge_statistics(&c, batch.n(), batch.mean_offset(), batch.scatter());
      c.log_odds = static_cast<float>(0.405465 * n - 0.2 * (cell_index % 5));
      c.class_points = {static_cast<std::uint32_t>(n), 0u, 0u};  // a static map: every point is S (as the builder counts)
      s.keys.push_back(key);
      s.cells.push_back(c);
      per_cell.push_back(pts);
    }
    a.submaps.push_back(std::move(s));
    a.cell_points.push_back(std::move(per_cell));
  }
  return a;
}

}  // namespace steadymap::testing
