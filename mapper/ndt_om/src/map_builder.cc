#include "steadymap/ndt_om/map_builder.h"

#include <cmath>
#include <utility>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/io/archive.h"

namespace steadymap {

MapBuilder::MapBuilder(const NdtOmConfig& config, const ArchiveMetadata& metadata) : builder_(config), metadata_(metadata) {
  metadata_.map_parameters() = config.map_parameters();
}

void MapBuilder::stream_finished_submaps(std::vector<Eigen::Vector3d> origins_world, SubmapSink sink) {
  if (scans_inserted_ != 0 || finished_) throw InputError("MapBuilder::stream_finished_submaps: call it before the first insert");
  origins_world_ = std::move(origins_world);
  sink_ = std::move(sink);
}

void MapBuilder::insert(const Eigen::Isometry3d& T_world_sensor, const std::vector<Eigen::Vector3d>& points_sensor,
                        const std::vector<DynamicClass>& classes) {
  const Eigen::Map<const Eigen::Matrix3Xd> points(points_sensor.empty() ? nullptr : points_sensor.front().data(), 3,
                                                  static_cast<Eigen::Index>(points_sensor.size()));
  insert(T_world_sensor, points, classes);
}

void MapBuilder::insert(const Eigen::Isometry3d& T_world_sensor, const Eigen::Ref<const Eigen::Matrix3Xd>& points_sensor,
                        const std::vector<DynamicClass>& classes) {
  const auto n = static_cast<std::size_t>(points_sensor.cols());
  if (!classes.empty() && classes.size() != n) {
    throw InputError("MapBuilder::insert: expected one class per point (" + std::to_string(n) + "), found " +
                     std::to_string(classes.size()));
  }
  scan_.origin_world = T_world_sensor.translation();
  scan_.points_world.resize(n);
  for (std::size_t i = 0; i < n; ++i) scan_.points_world[i] = T_world_sensor * points_sensor.col(static_cast<Eigen::Index>(i));
  scan_.classes = classes;
  insert(scan_);
}

void MapBuilder::insert(const MapScan& scan_world) {
  if (finished_) throw InputError("MapBuilder::insert: the map was already finished");
  if (sink_ && scans_inserted_ >= origins_world_.size()) {
    throw InputError("MapBuilder::insert: more scans than the " + std::to_string(origins_world_.size()) +
                     " origins given to stream_finished_submaps");
  }
  builder_.insert(scan_world);
  ++scans_inserted_;
  if (sink_) stream_finished();
}

std::uint64_t MapBuilder::last_scan_reaching(const TileKey& tile) {
  if (const auto it = last_scan_.find(tile); it != last_scan_.end()) return it->second;
  const NdtOmConfig& c = builder_.config();
  // A scan reaches cells whose centre lies within max_ray_length of its origin; a cell's box
  // reaches half a diagonal further (and a millimetre for rounding).
  const double reach = c.occupancy.max_ray_length + c.voxel_size * std::sqrt(3.0) + 1e-3;
  const Eigen::Vector3d lo = c.tiling.tile_min(tile), hi = c.tiling.tile_max(tile);
  std::uint64_t last = 0;
  for (std::size_t k = origins_world_.size(); k-- > 0;) {
    const Eigen::Vector3d d = (lo - origins_world_[k]).cwiseMax(origins_world_[k] - hi).cwiseMax(0.0);  // point to box
    if (d.squaredNorm() <= reach * reach) {
      last = k;
      break;
    }
  }
  last_scan_.emplace(tile, last);
  return last;
}

void MapBuilder::stream_finished() {
  const std::uint64_t done = scans_inserted_ - 1;  // index of the scan just inserted
  for (const TileKey& tile : builder_.tiles()) {
    if (last_scan_reaching(tile) > done) continue;
    Submap submap = builder_.take_submap(tile);
    if (!submap.cells.empty()) sink_(std::move(submap));
  }
}

NdtMap MapBuilder::finish() {
  NdtMap map;
  map.metadata = metadata_;
  if (!finished_) {
    for (const TileKey& tile : builder_.tiles()) {
      Submap submap = builder_.take_submap(tile);
      if (submap.cells.empty()) continue;
      if (sink_) {
        sink_(std::move(submap));
      } else {
        map.submaps.push_back(std::move(submap));
      }
    }
  }
  finished_ = true;
  map.normalize();
  return map;
}

void MapBuilder::write(const std::string& path) { write_map(path, finish()); }

BuilderSnapshot MapBuilder::snapshot() const {
  BuilderSnapshot s;
  for (const TileKey& tile : builder_.tiles()) s.submaps.push_back(builder_.snapshot_submap(tile));
  s.counters = builder_.counters();
  s.scans_inserted = scans_inserted_;
  return s;
}

void MapBuilder::restore(const BuilderSnapshot& snapshot) {
  if (finished_) throw InputError("MapBuilder::restore: the map was already finished");
  builder_.restore(snapshot.submaps, snapshot.counters);
  scans_inserted_ = snapshot.scans_inserted;
}

}  // namespace steadymap
