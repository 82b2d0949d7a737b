// The partition's output pinned on a synthetic street of RobotCar size (32 rings, ~30 k points per
// scan): the ground line, the clusters, the tracks and the classes of every point, hashed bit for
// bit over 30 scans, with labels and without. Implementation changes (speed-ups) must leave it
// unchanged; a change of the algorithm changes the pin, on purpose, with the reason in its commit.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/partition/partition.h"

namespace steadymap {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Deterministic noise, the same on every platform (no std:: distributions).
struct Lcg {
  std::uint64_t s;
  double uniform() {  // [0, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

/// A box standing on the ground (heights up from the ground at its centre), moving at `velocity`.
struct Box {
  Eigen::Vector2d centre, size;  // xy [m]
  double bottom, top;            // above the ground [m]
  Eigen::Vector2d velocity;      // [m/s]
  std::uint32_t label;
};

double ground_up(double x) { return -1.9 + 0.02 * x; }  // world z down: up = −z

/// The street at time t: parked cars and a lorry at the kerb, a wall behind them, two moving cars,
/// a walking person.
std::vector<Box> street(double t) {
  std::vector<Box> boxes;
  for (int i = 0; i < 7; ++i) boxes.push_back({{-8.0 + 6.2 * i, 4.2}, {4.4, 1.8}, 0.2, 1.5, {0, 0}, 10});
  boxes.push_back({{40.0, 4.8}, {9.0, 2.5}, 0.4, 3.6, {0, 0}, 18});  // lorry
  boxes.push_back({{10.0, 11.0}, {100.0, 0.4}, 0.0, 3.0, {0, 0}, 50});  // wall
  boxes.push_back({{-12.0 + 11.0 * t, -2.0}, {4.6, 1.9}, 0.2, 1.45, {11.0, 0.0}, 10});  // overtaking
  boxes.push_back({{45.0 - 9.0 * t, -5.5}, {4.2, 1.8}, 0.2, 1.6, {-9.0, 0.0}, 10});   // oncoming
  boxes.push_back({{6.0 + 1.4 * t, 7.0}, {0.5, 0.5}, 0.0, 1.75, {1.4, 0.0}, 30});    // pedestrian
  return boxes;
}

/// Ray–box slab test in the up frame; the entry distance or +inf.
double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
  const double g = ground_up(b.centre.x());
  const Eigen::Vector3d lo(b.centre.x() - b.size.x() / 2, b.centre.y() - b.size.y() / 2, g + b.bottom);
  const Eigen::Vector3d hi(b.centre.x() + b.size.x() / 2, b.centre.y() + b.size.y() / 2, g + b.top);
  double t0 = 0.0, t1 = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo[a] || o[a] > hi[a]) return INFINITY;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return INFINITY;
  }
  return t0;
}

/// One sweep from a sensor at xy, yaw: 32 rings (−30° … +10°), 0.2° azimuth steps, firing order
/// (azimuth-major, as the Velodyne .bin files); points in the sensor frame (z down), labels.
void sweep(double t, const Eigen::Vector2d& xy, double yaw, Lcg* rng, std::vector<Eigen::Vector3f>* pts,
           std::vector<std::uint32_t>* labels) {
  pts->clear();
  labels->clear();
  const std::vector<Box> boxes = street(t);
  const Eigen::Vector3d o(xy.x(), xy.y(), 0.0);  // the sensor, up frame
  const Eigen::Matrix3d R_sensor_world = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int k = 0; k < 1800; ++k) {
    const double az = yaw + 2.0 * kPi * k / 1800.0;
    for (int ring = 0; ring < 32; ++ring) {
      const double el = (-30.0 + 40.0 * ring / 31.0) * kPi / 180.0;
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      double range = INFINITY;
      std::uint32_t label = 0;
      if (d.z() < -1e-6) {  // the ground plane up = −1.9 + 0.02 x
        const double tg = (-1.9 + 0.02 * o.x() - o.z()) / (d.z() - 0.02 * d.x());
        if (tg > 0.0) range = tg, label = 40;
      }
      for (const Box& b : boxes) {
        const double tb = hit_box(o, d, b);
        if (tb < range) range = tb, label = b.label;
      }
      if (!(range < 70.0) || rng->uniform() < 0.03) continue;  // out of range, or dropped
      range += 0.02 * (rng->uniform() - 0.5);
      const Eigen::Vector3d up = range * d;
      pts->push_back((R_sensor_world * Eigen::Vector3d(up.x(), up.y(), -up.z())).cast<float>());
      labels->push_back(label);
    }
  }
}

struct Hash {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    bytes(v.data(), v.size() * sizeof(T));
  }
  void num(double d) { bytes(&d, sizeof d); }
};

/// Hash of every output of 30 scans; *dynamic_of_moving: share of the moving cars' points that are
/// dynamic in the last scan, *dynamic_of_parked: of the parked cars' points.
std::uint64_t run(bool labelled, std::size_t* points, double* dynamic_of_moving, double* dynamic_of_parked) {
  PartitionConfig config;
  config.semantic_filter = labelled;
  config.dynamic_filter = true;
  Partitioner partition(config);
  Lcg rng{42};
  Hash hash;
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> labels;
  std::vector<DynamicClass> classes;
  *points = 0;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.05 * k, yaw = 0.004 * k;
    const Eigen::Vector2d xy(6.0 * t, 0.2 * t);
    sweep(t, xy, yaw, &rng, &pts, &labels);
    PartitionScan scan;
    scan.stamp_us = 1547131046710002 + 50000 * k;
    scan.points_sensor = &pts;
    scan.labels = labelled ? &labels : nullptr;
    scan.T_world_sensor = Eigen::Translation3d(xy.x(), xy.y(), 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    partition.classify(scan, &classes);
    *points += pts.size();
    const DynamicFilter& f = partition.dynamic_filter();
    hash.vec(classes);
    hash.vec(f.ground().height_above_ground);
    hash.vec(f.ground().is_ground);
    hash.vec(f.cluster_of());
    for (const Cluster& c : f.clusters()) hash.num(c.points), hash.num(c.centroid_level.x()), hash.num(c.centroid_level.y());
    for (const Track& tr : f.tracker().tracks()) {
      hash.num(static_cast<double>(tr.id)), hash.num(tr.speed), hash.num(tr.moving);
      hash.num(tr.registered.back().x()), hash.num(tr.registered.back().y());
      hash.num(tr.velocity.x()), hash.num(tr.velocity.y());
    }
  }
  // The last scan: which of the cars' points are dynamic (the moving cars are the ones hit with
  // label 10 at y < 0 in the world: the parked ones stand at y > 3).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.004 * 29, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::size_t moving = 0, moving_dyn = 0, parked = 0, parked_dyn = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (labels[i] != 10) continue;
    const double y = (R * pts[i].cast<double>()).y() + 0.2 * 0.05 * 29;
    const bool dyn = classes[i] == DynamicClass::kDynamic;
    if (y < 0.0) ++moving, moving_dyn += dyn;
    else ++parked, parked_dyn += dyn;
  }
  *dynamic_of_moving = moving ? static_cast<double>(moving_dyn) / moving : 0.0;
  *dynamic_of_parked = parked ? static_cast<double>(parked_dyn) / parked : 1.0;
  return hash.h;
}

TEST(PartitionPinned, ARobotCarSizedStreetGivesThePinnedOutputWithLabels) {
  std::size_t points = 0;
  double moving = 0, parked = 0;
  const std::uint64_t h = run(true, &points, &moving, &parked);
  EXPECT_GT(points / 30, 25000u);
  EXPECT_GT(moving, 0.9);
  EXPECT_LT(parked, 0.01);
  EXPECT_EQ(h, 0xe3d6ad252f5ab466ULL) << std::hex << h;
}

TEST(PartitionPinned, ARobotCarSizedStreetGivesThePinnedOutputWithoutLabels) {
  std::size_t points = 0;
  double moving = 0, parked = 0;
  const std::uint64_t h = run(false, &points, &moving, &parked);
  EXPECT_GT(moving, 0.9);
  EXPECT_LT(parked, 0.01);
  EXPECT_EQ(h, 0x9f946dfb4e42283dULL) << std::hex << h;
}

}  // namespace
}  // namespace steadymap
