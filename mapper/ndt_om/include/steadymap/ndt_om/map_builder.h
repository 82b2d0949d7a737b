#pragma once
// The one way to build a map, for the CLI's build job, the Python module and programs that build a
// map from their own clouds:
//
//   steadymap::MapBuilder builder;                        // NdtOmConfig defaults (0.6 m cells)
//   builder.insert(T_world_sensor, points_sensor);        // per scan: pose + points (+ classes)
//   steadymap::NdtMap map = builder.finish();             // hand the map over in memory ...
//   builder.write("map.h5");                              // ... or write it as an archive
//
// Frames: points in the sensor frame [m], T_world_sensor the sensor's pose in the map's world
// frame (the sensor origin is where the rays start). The archive's metadata is the config's
// parameters plus what `metadata` gives (georeference, sources, extra); a map is the same whether it
// is handed over, written or streamed.
//
// Long builds stream: given the sensor origin of every scan to come (stream_finished_submaps), the
// builder hands each submap to a sink as soon as no later scan can reach it (a scan touches cells
// within max_ray_length of its origin only), so memory holds only the submaps near the vehicle.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/core/map_metadata.h"
#include "steadymap/formats/core/ndt_map.h"
#include "steadymap/ndt_om/ndt_om_builder.h"

namespace steadymap {

/// Receives each finished submap (cells sorted by key); never an empty one.
using SubmapSink = std::function<void(Submap)>;

/// What a checkpoint needs to resume a build to the same map: every submap still in memory (free
/// cells included), the counters and how many scans were inserted.
struct BuilderSnapshot {
  std::vector<Submap> submaps;
  BuilderCounters counters;
  std::uint64_t scans_inserted = 0;
};

class MapBuilder {
 public:
  /// Throws InputError when config.validate() fails. metadata's parameters (voxel size, tiling,
  /// classes, occupancy, gaussian) are replaced by the config's.
  explicit MapBuilder(const NdtOmConfig& config = {}, const ArchiveMetadata& metadata = {});

  /// Streams submaps to `sink` once no later scan can reach them. origins_world[k] is the sensor
  /// origin of the k-th scan that will be inserted (every scan, in order) [m, world]. Call before
  /// the first insert.
  void stream_finished_submaps(std::vector<Eigen::Vector3d> origins_world, SubmapSink sink);

  /// Fuses one scan: points_sensor [m, sensor frame], classes one per point or empty (unknown:
  /// δm must then be all classes). Throws InputError on a size mismatch or after finish().
  void insert(const Eigen::Isometry3d& T_world_sensor, const std::vector<Eigen::Vector3d>& points_sensor,
              const std::vector<DynamicClass>& classes = {});
  /// The same with points as the columns of a 3 × N matrix.
  void insert(const Eigen::Isometry3d& T_world_sensor, const Eigen::Ref<const Eigen::Matrix3Xd>& points_sensor,
              const std::vector<DynamicClass>& classes = {});
  /// The same with the scan already in the world frame.
  void insert(const MapScan& scan_world);

  /// Takes every submap out of the builder: the finished map (submaps and cells sorted by key, as
  /// an archive holds them). When streaming, the remaining submaps go to the sink instead and the
  /// map returned holds the metadata only. The builder is empty afterwards; insert() throws.
  NdtMap finish();
  /// finish() and write the map as an archive at path (atomically).
  void write(const std::string& path);

  /// The state to resume from (restore), without changing the builder.
  BuilderSnapshot snapshot() const;
  /// Continues a build from a snapshot (the same config, and for streaming the same origins).
  void restore(const BuilderSnapshot& snapshot);

  const NdtOmConfig& config() const { return builder_.config(); }
  /// The archive's metadata: the config's parameters and the metadata given.
  const ArchiveMetadata& metadata() const { return metadata_; }
  const BuilderCounters& counters() const { return builder_.counters(); }
  std::size_t cells_in_memory() const { return builder_.cells_in_memory(); }
  std::uint64_t scans_inserted() const { return scans_inserted_; }

 private:
  /// Index of the last scan whose rays can reach `tile`.
  std::uint64_t last_scan_reaching(const TileKey& tile);
  void stream_finished();

  NdtOmBuilder builder_;
  ArchiveMetadata metadata_;
  MapScan scan_;  ///< Reused between inserts.
  bool finished_ = false;
  std::uint64_t scans_inserted_ = 0;
  std::vector<Eigen::Vector3d> origins_world_;  ///< Of every scan, when streaming.
  SubmapSink sink_;
  std::map<TileKey, std::uint64_t> last_scan_;  ///< Cache of last_scan_reaching.
};

}  // namespace steadymap
