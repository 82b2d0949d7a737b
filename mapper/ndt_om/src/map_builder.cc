#include "steadymap/ndt_om/map_builder.h"

#include <utility>

#include "steadymap/formats/core/error.h"

namespace steadymap {

MapBuilder::MapBuilder(const NdtOmConfig& config, const ArchiveMetadata& metadata) : builder_(config), metadata_(metadata) {
  metadata_.voxel_size = config.voxel_size;
  metadata_.tiling = config.tiling;
  metadata_.map_classes = config.map_classes;
  metadata_.occupancy = config.occupancy;
  metadata_.gaussian = config.gaussian;
}

void MapBuilder::insert(const Eigen::Isometry3d& T_world_sensor, const std::vector<Eigen::Vector3d>& points_sensor,
                        const std::vector<DynamicClass>& classes) {
  const Eigen::Map<const Eigen::Matrix3Xd> points(points_sensor.empty() ? nullptr : points_sensor.front().data(), 3,
                                                  static_cast<Eigen::Index>(points_sensor.size()));
  insert(T_world_sensor, points, classes);
}

void MapBuilder::insert(const Eigen::Isometry3d& T_world_sensor, const Eigen::Ref<const Eigen::Matrix3Xd>& points_sensor,
                        const std::vector<DynamicClass>& classes) {
  if (finished_) throw InputError("MapBuilder::insert: the map was already finished");
  const auto n = static_cast<std::size_t>(points_sensor.cols());
  if (!classes.empty() && classes.size() != n) {
    throw InputError("MapBuilder::insert: expected one class per point (" + std::to_string(n) + "), found " +
                     std::to_string(classes.size()));
  }
  scan_.origin_world = T_world_sensor.translation();
  scan_.points_world.resize(n);
  for (std::size_t i = 0; i < n; ++i) scan_.points_world[i] = T_world_sensor * points_sensor.col(static_cast<Eigen::Index>(i));
  scan_.classes = classes;
  builder_.insert(scan_);
}

NdtMap MapBuilder::finish() {
  NdtMap map;
  map.metadata = metadata_;
  if (!finished_) {
    for (const TileKey& tile : builder_.tiles()) {
      Submap submap = builder_.take_submap(tile);
      if (!submap.cells.empty()) map.submaps.push_back(std::move(submap));
    }
  }
  finished_ = true;
  map.normalize();
  return map;
}

void MapBuilder::write(const std::string& path) { write_map(path, finish()); }

}  // namespace steadymap
