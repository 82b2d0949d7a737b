// Uses the installed steadymap localizer: writes a one-wall map archive (or opens MAP.h5 given on
// the command line), localises a few synthetic scans of the wall and prints the estimates.
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include <steadymap/formats/io/archive.h>
#include <steadymap/localizer/ndt_mcl.h>

namespace {

// A wall at x = 10 m (world frame, z down) sampled every 5 cm, fused into 0.6 m NDT cells.
std::vector<Eigen::Vector3d> wall_points() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 60; ++j) points.emplace_back(10.0 + 0.01 * ((i + j) % 3), -10.0 + 0.05 * i + 0.025, -0.025 - 0.05 * j);
  }
  // A second, perpendicular wall so that the position is observable along both axes.
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 60; ++j) points.emplace_back(0.025 + 0.05 * i, 10.0 + 0.01 * ((i + j) % 3), -0.025 - 0.05 * j);
  }
  return points;
}

std::string write_map(const std::string& path) {
  steadymap::ArchiveMetadata metadata;
  std::map<steadymap::CellKey, steadymap::PointBatch> batches;
  for (const Eigen::Vector3d& p : wall_points()) {
    const steadymap::CellKey k = steadymap::cell_key_of(p, metadata.voxel_size);
    batches.try_emplace(k, steadymap::cell_center(k, metadata.voxel_size)).first->second.add(p);
  }
  std::map<steadymap::TileKey, steadymap::Submap> submaps;  // each cell goes to the tile of its centre
  for (const auto& [key, batch] : batches) {
    steadymap::NdtCell cell;
    steadymap::merge_statistics(&cell, batch.n(), batch.mean_offset(), batch.scatter());
    cell.log_odds = 10.0f;
    steadymap::Submap& submap = submaps[metadata.tiling.tile_of_cell(key, metadata.voxel_size)];
    submap.key = metadata.tiling.tile_of_cell(key, metadata.voxel_size);
    submap.keys.push_back(key);
    submap.cells.push_back(cell);
  }
  std::vector<steadymap::Submap> list;
  for (auto& entry : submaps) list.push_back(std::move(entry.second));
  steadymap::write_archive(path, metadata, std::move(list));
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string map = argc > 1 ? argv[1] : write_map("localizer_consumer_map.h5");
  steadymap::NdtMclConfig config;
  config.num_particles = 200;
  steadymap::NdtMcl mcl(config, map);
  const Eigen::Isometry3d start = steadymap::se3_from_xyzrpy(2.0, 3.0, -1.0, 0.0, 0.0, 0.0);
  mcl.initialize_gaussian(start, steadymap::GaussianInit{0.5, 0.05});
  // The vehicle stands at the start pose; its scan sees both walls (vehicle frame).
  std::vector<Eigen::Vector3f> scan;
  for (const Eigen::Vector3d& p : wall_points()) scan.push_back((start.inverse() * p).cast<float>());
  for (int k = 0; k < 10; ++k) {
    mcl.predict(Eigen::Isometry3d::Identity());
    const steadymap::LocalizationResult r = mcl.update(scan);
    std::printf("update %d: %s x %.3f y %.3f yaw %.4f (%s)\n", k, steadymap::to_string(r.status), r.pose.x, r.pose.y,
                r.pose.yaw, r.message.c_str());
  }
  const steadymap::LocalizationResult r = mcl.estimate();
  const bool ok = std::hypot(r.pose.x - 2.0, r.pose.y - 3.0) < 0.2;
  std::printf("%s\n", ok ? "localizer_consumer: OK" : "localizer_consumer: estimate too far from (2, 3)");
  return ok ? 0 : 1;
}
