#pragma once
// Test helpers: an archive read whole (metadata, index, every submap) and compared field by field,
// for round trips (migrate) and corruption tests (a flipped byte must not change the map silently).
#include <sstream>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive.h"

namespace steadymap::testing {

struct WholeMap {
  int major = 0, minor = 0;
  ArchiveMetadata metadata;
  std::vector<SubmapInfo> index;
  std::vector<Submap> submaps;  ///< In index order, cells as read (sorted by key).
};

inline WholeMap read_whole_map(const std::string& path) {
  const ArchiveReader reader(path);
  WholeMap m{reader.version_major(), reader.version_minor(), reader.metadata(), reader.index(), {}};
  for (const SubmapInfo& info : reader.index()) m.submaps.push_back(reader.load_submap(info.key));
  return m;
}

/// Empty when equal, else the first difference. `ignore_writer` skips writer_version and the
/// provenance key `migrated_from` (what migrate changes).
inline std::string metadata_difference(const ArchiveMetadata& a, const ArchiveMetadata& b, bool ignore_writer = false) {
  auto extra_a = a.extra, extra_b = b.extra;
  if (ignore_writer) extra_a.erase("migrated_from"), extra_b.erase("migrated_from");
  if (!ignore_writer && a.writer_version != b.writer_version) return "writer_version";
  if (a.voxel_size != b.voxel_size || a.tiling.size != b.tiling.size || a.tiling.origin != b.tiling.origin) return "voxel size or tiling";
  if (a.map_classes.to_string() != b.map_classes.to_string()) return "map_classes";
  const OccupancyParams &o = a.occupancy, &p = b.occupancy;
  if (o.hit_log_odds != p.hit_log_odds || o.miss_log_odds_empty != p.miss_log_odds_empty || o.max_ray_length != p.max_ray_length ||
      o.clamp != p.clamp || o.free_lik_min != p.free_lik_min || o.free_lik_scale != p.free_lik_scale ||
      o.sensor_noise != p.sensor_noise || o.range_noise_divisor != p.range_noise_divisor ||
      o.stop_before_hit_cells != p.stop_before_hit_cells) {
    return "occupancy parameters";
  }
  if (a.gaussian.min_points != b.gaussian.min_points || a.gaussian.min_eigen_ratio != b.gaussian.min_eigen_ratio) return "gaussian";
  const Georeference &g = a.georeference, &h = b.georeference;
  if (g.frame_definition != h.frame_definition || g.utm_zone != h.utm_zone || g.origin_ned != h.origin_ned || g.origin_rpy != h.origin_rpy) {
    return "georeference";
  }
  if (a.sources != b.sources) return "sources";
  if (extra_a != extra_b) return "provenance";
  return "";
}

/// Empty when both maps hold the same metadata, index (digests aside) and cells.
inline std::string map_difference(const WholeMap& a, const WholeMap& b, bool ignore_writer = false) {
  const std::string meta = metadata_difference(a.metadata, b.metadata, ignore_writer);
  if (!meta.empty()) return "metadata: " + meta;
  if (a.index.size() != b.index.size()) return "submap count";
  for (std::size_t i = 0; i < a.index.size(); ++i) {
    const SubmapInfo &x = a.index[i], &y = b.index[i];
    const std::string name = submap_group_name(x.key);
    if (x.key != y.key || x.bounds_min != y.bounds_min || x.bounds_max != y.bounds_max || x.cell_count != y.cell_count) return "index row " + name;
    if (a.submaps[i].keys != b.submaps[i].keys) return "cell keys of " + name;
    for (std::size_t j = 0; j < a.submaps[i].cells.size(); ++j) {
      if (a.submaps[i].cells[j] != b.submaps[i].cells[j]) return "cell " + std::to_string(j) + " of " + name;
    }
  }
  return "";
}

}  // namespace steadymap::testing
