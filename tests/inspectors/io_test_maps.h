#pragma once
// Small synthetic maps with known content for the diff / render / export tests: a static map (S
// points only) and a baseline map of the same place that also holds parked cars (E points), built
// from explicit points so every count is known.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive.h"

namespace steadymap::testing {

inline ArchiveMetadata test_metadata(ClassSet classes) {
  ArchiveMetadata m;
  m.voxel_size = 0.6;
  m.map_classes = classes;
  m.georeference.utm_zone = "30U";
  m.georeference.origin_ned = {5735848.358489, 620057.410348, -114.696263};
  m.georeference.origin_rpy = {0.034337, -0.018738, 0.047108};
  m.sources = {{"2019-01-10-11-46-21-radar-oxford-10k", 1547119582000000, 1547122001000000}};
  return m;
}

/// A cell at `key` fused from n_s static, n_e semi-static and n_d dynamic points spread around the
/// centre (seeded, so the same arguments give the same cell).
inline NdtCell make_cell(const CellKey& key, double voxel, int n_s, int n_e, int n_d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.07);
  const Eigen::Vector3d centre = cell_center(key, voxel);
  PointBatch batch(centre);
  const int n = n_s + n_e + n_d;
  for (int j = 0; j < n; ++j) batch.add(centre + Eigen::Vector3d(noise(rng), noise(rng), 0.5 * noise(rng)));
  NdtCell c;
  merge_statistics(&c, batch.n(), batch.mean_offset(), batch.scatter());
  c.log_odds = static_cast<float>(0.405465 * n);
  c.class_points = {std::uint32_t(n_s), std::uint32_t(n_e), std::uint32_t(n_d)};
  return c;
}

/// Groups cells by tile and writes an archive.
inline void write_cells(const std::string& path, const ArchiveMetadata& m, const std::vector<CellKey>& keys,
                        const std::vector<NdtCell>& cells) {
  std::vector<Submap> submaps;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const TileKey t = m.tiling.tile_of_cell(keys[i], m.voxel_size);
    auto it = std::find_if(submaps.begin(), submaps.end(), [&](const Submap& s) { return s.key == t; });
    if (it == submaps.end()) {
      submaps.push_back(Submap{t, {}, {}});
      it = submaps.end() - 1;
    }
    it->keys.push_back(keys[i]);
    it->cells.push_back(cells[i]);
  }
  write_archive(path, m, std::move(submaps));
}

/// The static and baseline maps of one street.
struct StreetMaps {
  std::vector<CellKey> static_keys;            ///< Ground and a wall, in both maps, identical.
  std::vector<NdtCell> static_cells;
  std::vector<CellKey> car_keys;               ///< Parked cars: E points, in the baseline only.
  std::vector<NdtCell> car_cells;
  std::vector<CellKey> mixed_keys;             ///< S and E points in the baseline, S only in the static map.
  std::vector<NdtCell> mixed_baseline, mixed_static;
  std::uint64_t car_points = 0;                ///< E points in car_cells.
  std::uint64_t mixed_e_points = 0;            ///< E points in mixed_baseline.
  std::uint64_t static_points = 0;             ///< S points in every S-carrying cell of the static map.
};

/// A road along x (k = 16, z down: below the origin), a wall at y key 12, two parked cars at y keys
/// 8–9, spanning tiles (0,0,0) and (−1,0,0) (x keys −20 … 19).
inline StreetMaps make_street_maps() {
  StreetMaps s;
  const double v = 0.6;
  unsigned seed = 1;
  for (int x = -20; x < 20; ++x) {
    for (int y = 0; y < 8; ++y) {
      s.static_keys.push_back({x, y, 3});
      s.static_cells.push_back(make_cell(s.static_keys.back(), v, 6 + (x + y + 40) % 5, 0, 0, seed++));
    }
    for (int z = -4; z < 3; ++z) {
      s.static_keys.push_back({x, 12, z});
      s.static_cells.push_back(make_cell(s.static_keys.back(), v, 8, 0, 0, seed++));
    }
  }
  for (int car = 0; car < 2; ++car) {
    for (int x = 0; x < 7; ++x) {
      for (int y = 8; y < 10; ++y) {
        for (int z = 1; z < 3; ++z) {
          s.car_keys.push_back({car * 15 - 12 + x, y, z});
          s.car_cells.push_back(make_cell(s.car_keys.back(), v, 0, 5 + x % 3, 0, seed++));
          s.car_points += s.car_cells.back().class_points[1];
        }
      }
    }
  }
  for (int x = 0; x < 3; ++x) {  // Ground cells under a car's bumper: both classes in the baseline.
    const CellKey key{x - 12, 7, 3};
    const auto it = std::find(s.static_keys.begin(), s.static_keys.end(), key);
    const std::size_t i = static_cast<std::size_t>(it - s.static_keys.begin());
    s.mixed_keys.push_back(key);
    s.mixed_static.push_back(s.static_cells[i]);
    s.mixed_baseline.push_back(make_cell(key, v, s.static_cells[i].class_points[0], 4, 0, seed++));
    s.mixed_e_points += 4;
    s.static_keys.erase(it);
    s.static_cells.erase(s.static_cells.begin() + static_cast<std::ptrdiff_t>(i));
  }
  for (const NdtCell& c : s.static_cells) s.static_points += c.class_points[0];
  for (const NdtCell& c : s.mixed_static) s.static_points += c.class_points[0];
  return s;
}

inline void write_static_map(const std::string& path, const StreetMaps& s) {
  std::vector<CellKey> keys = s.static_keys;
  std::vector<NdtCell> cells = s.static_cells;
  keys.insert(keys.end(), s.mixed_keys.begin(), s.mixed_keys.end());
  cells.insert(cells.end(), s.mixed_static.begin(), s.mixed_static.end());
  write_cells(path, test_metadata(ClassSet::static_only()), keys, cells);
}

inline void write_baseline_map(const std::string& path, const StreetMaps& s) {
  std::vector<CellKey> keys = s.static_keys;
  std::vector<NdtCell> cells = s.static_cells;
  keys.insert(keys.end(), s.car_keys.begin(), s.car_keys.end());
  cells.insert(cells.end(), s.car_cells.begin(), s.car_cells.end());
  keys.insert(keys.end(), s.mixed_keys.begin(), s.mixed_keys.end());
  cells.insert(cells.end(), s.mixed_baseline.begin(), s.mixed_baseline.end());
  write_cells(path, test_metadata(ClassSet::all()), keys, cells);
}

}  // namespace steadymap::testing
