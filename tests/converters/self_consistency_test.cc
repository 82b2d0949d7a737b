// Two real scans ~1 s (≈ 8 m of driving) apart, placed with the ground-truth poses and the
// extrinsics, must overlap: the median nearest-neighbour distance of the second scan's non-ground
// points to the first scan is far lower than with identity extrinsics, a mirrored-y reading of
// the odometry, or no motion at all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "converters_test_util.h"
#include "steadymap/converters/ground_truth.h"

namespace steadymap {
namespace {

/// Exact nearest neighbour up to cell · reach metres (distances beyond are reported as that cap).
class VoxelNeighbours {
 public:
  VoxelNeighbours(const std::vector<Eigen::Vector3f>& points, double cell) : cell_(cell) {
    for (const Eigen::Vector3f& p : points) cells_[key(p, 0, 0, 0)].push_back(p);
  }
  double distance(const Eigen::Vector3f& p, int reach) const {
    double best = std::pow(cell_ * reach, 2);
    for (int dx = -reach; dx <= reach; ++dx) {
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dz = -reach; dz <= reach; ++dz) {
          const auto it = cells_.find(key(p, dx, dy, dz));
          if (it == cells_.end()) continue;
          for (const Eigen::Vector3f& q : it->second) best = std::min(best, static_cast<double>((q - p).squaredNorm()));
        }
      }
    }
    return std::sqrt(best);
  }

 private:
  std::int64_t key(const Eigen::Vector3f& p, int dx, int dy, int dz) const {
    const auto c = [&](float v, int d) { return static_cast<std::int64_t>(std::floor(v / cell_)) + d + (1 << 20); };
    return (c(p.x(), dx) << 42) | (c(p.y(), dy) << 21) | c(p.z(), dz);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3f>> cells_;
};

std::vector<Eigen::Vector3f> placed(const VelodyneScan& scan, const Eigen::Isometry3d& T_world_velo,
                                    bool non_ground_only) {
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::Vector3f& p : scan.points_sensor) {
    if (non_ground_only && p.z() > 1.0f) continue;  // z down: the ground is at +1.5…+2.4 m
    out.push_back((T_world_velo * p.cast<double>()).cast<float>());
  }
  return out;
}

double median_nn(const VelodyneScan& a, const Eigen::Isometry3d& T_world_a, const VelodyneScan& b,
                 const Eigen::Isometry3d& T_world_b) {
  const VoxelNeighbours first(placed(a, T_world_a, false), 1.0);
  std::vector<double> d;
  for (const Eigen::Vector3f& p : placed(b, T_world_b, true)) d.push_back(first.distance(p, 2));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

Eigen::Isometry3d at(const Trajectory& T, Timestamp t) {
  Eigen::Isometry3d pose;
  EXPECT_TRUE(T.at(t, &pose)) << t;
  return pose;
}

TEST(SelfConsistency, GroundTruthAndExtrinsicsMakeScansOneSecondApartOverlap) {
  const Traversal traversal(test::robotcar_sample());
  const GroundTruthResult gt = align_ground_truth(traversal, world_frame_of(traversal), PoseOptions{});
  const Timestamp ta = traversal.velodyne_stamps()[0], tb = traversal.velodyne_stamps()[19];  // 0.948 s apart
  const VelodyneScan a = traversal.read_scan(ta), b = traversal.read_scan(tb);
  const Eigen::Isometry3d T_radar_velo = gt.extrinsics.T_radar_velo();
  const double good = median_nn(a, at(gt.T_world_radar, ta) * T_radar_velo, b, at(gt.T_world_radar, tb) * T_radar_velo);
  const double identity = median_nn(a, at(gt.T_world_radar, ta), b, at(gt.T_world_radar, tb));
  std::vector<RadarOdometryRecord> rows = traversal.read_radar_odometry();
  for (RadarOdometryRecord& r : rows) {
    r.y = -r.y;
    r.yaw = -r.yaw;
  }
  const Trajectory mirrored_chain = chain_radar_odometry(rows);
  const double mirrored = median_nn(a, at(mirrored_chain, ta) * T_radar_velo, b, at(mirrored_chain, tb) * T_radar_velo);
  const double no_motion = median_nn(a, T_radar_velo, b, T_radar_velo);
  std::printf(
      "median NN distance: gt+extrinsics %.3f m, identity extrinsics %.3f m, mirrored y %.3f m, no motion %.3f m\n",
      good, identity, mirrored, no_motion);
  EXPECT_LT(good, 0.3);
  EXPECT_GT(identity, 3.0 * good);
  EXPECT_GT(mirrored, 2.5 * good);
  EXPECT_GT(no_motion, 3.0 * good);
  // The scan at tb is also the one the aligned Velodyne trajectory holds.
  EXPECT_TRUE(gt.T_world_velo.poses()[19].T_world_body.isApprox(at(gt.T_world_radar, tb) * T_radar_velo, 1e-12));
}

}  // namespace
}  // namespace steadymap
