// Uses the installed steadymap map builder and localizer without touching a file: builds an NDT-OM
// map of two walls from three scans taken at known poses, then localises a scan taken elsewhere.
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <steadymap/localizer/ndt_mcl.h>
#include <steadymap/ndt_om/map_builder.h>

namespace {

// Two perpendicular walls (world frame, z down: the walls reach up from z = 0 to z = -3 m).
std::vector<Eigen::Vector3d> walls_world() {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 400; ++i) {
    for (int j = 0; j < 60; ++j) points.emplace_back(10.0 + 0.01 * ((i + j) % 3), -10.0 + 0.05 * i + 0.025, -0.025 - 0.05 * j);
  }
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 60; ++j) points.emplace_back(0.025 + 0.05 * i, 10.0 + 0.01 * ((i + j) % 3), -0.025 - 0.05 * j);
  }
  return points;
}

// What a sensor at T_world_sensor sees of the walls, in its own frame.
std::vector<Eigen::Vector3d> scan_from(const Eigen::Isometry3d& T_world_sensor) {
  std::vector<Eigen::Vector3d> points_sensor;
  for (const Eigen::Vector3d& p : walls_world()) points_sensor.push_back(T_world_sensor.inverse() * p);
  return points_sensor;
}

}  // namespace

int main() {
  // 1. Build: insert each scan with its pose, then hand the map over.
  steadymap::MapBuilder builder;
  for (double x : {0.0, 1.0, 2.0}) {
    const Eigen::Isometry3d T_world_sensor = steadymap::se3_from_xyzrpy(x, 0.0, -1.0, 0.0, 0.0, 0.0);
    builder.insert(T_world_sensor, scan_from(T_world_sensor));
  }
  auto map = std::make_shared<const steadymap::NdtMap>(builder.finish());
  std::printf("map: %llu cells in %zu submaps\n", static_cast<unsigned long long>(map->total_cells()), map->submaps.size());

  // 2. Localise a scan taken at (2, 3) from a guess half a metre off.
  steadymap::NdtMclConfig config;
  config.num_particles = 200;
  steadymap::NdtMcl mcl(config, map);
  const Eigen::Isometry3d truth = steadymap::se3_from_xyzrpy(2.0, 3.0, -1.0, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d guess = steadymap::se3_from_xyzrpy(2.4, 2.7, -1.0, 0.0, 0.0, 0.0);
  mcl.initialize_gaussian(guess, steadymap::GaussianInit{0.5, 0.05});
  std::vector<Eigen::Vector3f> scan;
  for (const Eigen::Vector3d& p : scan_from(truth)) scan.push_back(p.cast<float>());
  for (int k = 0; k < 10; ++k) {
    mcl.predict(Eigen::Isometry3d::Identity());
    const steadymap::LocalizationResult r = mcl.update(scan);
    std::printf("update %d: %s x %.3f y %.3f yaw %.4f\n", k, steadymap::to_string(r.status), r.pose.x, r.pose.y, r.pose.yaw);
  }
  const steadymap::LocalizationResult r = mcl.estimate();
  const bool ok = std::hypot(r.pose.x - 2.0, r.pose.y - 3.0) < 0.2;
  std::printf("%s\n", ok ? "map_in_memory: OK" : "map_in_memory: estimate too far from (2, 3)");
  return ok ? 0 : 1;
}
