#pragma once
// A small API over NdtOmBuilder for programs that build a map from their own clouds:
//
//   steadymap::MapBuilder builder;                        // NdtOmConfig defaults (0.6 m cells)
//   builder.insert(T_world_sensor, points_sensor);        // per scan: pose + points (+ classes)
//   steadymap::NdtMap map = builder.finish();             // hand the map over in memory ...
//   builder.write("map.h5");                              // ... or write it as an archive
//
// Frames: points in the sensor frame [m], T_world_sensor the sensor's pose in the map's world
// frame (the sensor origin is where the rays start). The archive's metadata is the config's
// parameters plus what `metadata` gives (georeference, sources, extra); a map is the same whether it
// is handed over or written.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/ndt_om/ndt_om_builder.h"

namespace steadymap {

class MapBuilder {
 public:
  /// Throws InputError when config.validate() fails. metadata's parameters (voxel size, tiling,
  /// classes, occupancy, gaussian) are replaced by the config's.
  explicit MapBuilder(const NdtOmConfig& config = {}, const ArchiveMetadata& metadata = {});

  /// Fuses one scan: points_sensor [m, sensor frame], classes one per point or empty (unknown:
  /// δm must then be all classes). Throws InputError on a size mismatch or after finish().
  void insert(const Eigen::Isometry3d& T_world_sensor, const std::vector<Eigen::Vector3d>& points_sensor,
              const std::vector<DynamicClass>& classes = {});
  /// The same with points as the columns of a 3 × N matrix.
  void insert(const Eigen::Isometry3d& T_world_sensor, const Eigen::Ref<const Eigen::Matrix3Xd>& points_sensor,
              const std::vector<DynamicClass>& classes = {});

  /// Takes every submap out of the builder: the finished map (submaps and cells sorted by key, as
  /// an archive holds them). The builder is empty afterwards; insert() throws.
  NdtMap finish();
  /// finish() and write the map as an archive at path (atomically).
  void write(const std::string& path);

  const NdtOmConfig& config() const { return builder_.config(); }
  const BuilderCounters& counters() const { return builder_.counters(); }

 private:
  NdtOmBuilder builder_;
  ArchiveMetadata metadata_;
  MapScan scan_;  ///< Reused between inserts.
  bool finished_ = false;
};

}  // namespace steadymap
