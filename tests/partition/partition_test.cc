// The partition f_d on synthetic scans: ground on a slope, clusters, tracks, and classes.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/formats/core/error.h"
#include "steadymap/partition/partition.h"

namespace steadymap {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A world (z down) sampled as points: ground rising 5 % along +x, boxes as point-filled surfaces.
struct World {
  struct Object {
    Eigen::Vector3d centre;  // world, z down; centre of the box's footprint on the ground
    Eigen::Vector3d size;    // length x, width y, height
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    std::uint32_t label = 10;
    int motion_label_every = 0;  // every n-th point is labelled 252 (moving-car) instead; 0 = none
  };
  std::vector<Object> objects;
  static double ground_z(double x) { return 1.9 - 0.05 * x; }

  /// Points (sensor frame = world axes, origin at sensor) and labels at time t for a sensor at p_sensor.
  void scan(double t, const Eigen::Vector3d& sensor, std::vector<Eigen::Vector3f>* pts, std::vector<std::uint32_t>* labels) const {
    pts->clear();
    labels->clear();
    for (double r = 3.0; r < 60.0; r += 0.4 + 0.02 * r) {
      for (double a = -kPi; a < kPi; a += 0.01) {
        const double x = sensor.x() + r * std::cos(a), y = sensor.y() + r * std::sin(a);
        pts->emplace_back((Eigen::Vector3d(x, y, ground_z(x)) - sensor).cast<float>());
        labels->push_back(40);
      }
    }
    for (const Object& o : objects) {
      const Eigen::Vector3d c = o.centre + o.velocity * t;
      int n = 0;
      for (double u = -0.5; u <= 0.5; u += 0.05) {
        for (double v = 0.0; v <= 1.0; v += 0.1) {
          const double h = 0.3 + v * (o.size.z() - 0.3);  // body from 0.3 m above the ground
          for (double side : {-0.5, 0.5}) {
            const Eigen::Vector3d along(c.x() + u * o.size.x(), c.y() + side * o.size.y(), 0.0);
            const Eigen::Vector3d across(c.x() + side * o.size.x(), c.y() + u * o.size.y(), 0.0);
            for (Eigen::Vector3d p : {along, across}) {
              p.z() = ground_z(p.x()) - h;
              pts->emplace_back((p - sensor).cast<float>());
              const bool motion = o.motion_label_every > 0 && ++n % o.motion_label_every == 0;
              labels->push_back(motion ? 252u : o.label);
            }
          }
        }
      }
    }
  }
};

TEST(GroundSegmentation, FollowsASlopeAndKeepsObjectsAbove) {
  World w;
  w.objects.push_back({{12, 3, 0}, {4.5, 1.8, 1.5}});
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> labels;
  w.scan(0.0, {0, 0, 0}, &pts, &labels);
  GroundResult g;
  segment_ground(pts, GroundConfig{}, &g);
  std::size_t ground_ok = 0, ground_n = 0, object_ok = 0, object_n = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (labels[i] == 40) {
      ++ground_n;
      ground_ok += g.is_ground[i];
      EXPECT_NEAR(g.height_above_ground[i], 0.0, 0.15) << pts[i].transpose();
    } else {
      ++object_n;
      object_ok += !g.is_ground[i];
    }
  }
  EXPECT_EQ(ground_ok, ground_n);  // the slope rises 3 m over 60 m: all of it is ground
  EXPECT_EQ(object_ok, object_n);  // the car body starts 0.3 m above the ground
}

TEST(GroundSegmentation, AFarFirstGroundBinDoesNotLiftTheGroundOverANearCar) {
  // One azimuth: a car right behind hides the near ground (its rear face at 6 m, 0.3–1.5 m above
  // the road); the first ground seen is 40–60 m out on a road rising 4 %. Before that first
  // ground bin the line runs up from the prior under the sensor, so the car stays above it
  // (held flat at the far bin's height, it would bury the car).
  const auto road_up = [](double r) { return -1.9 + 0.04 * r; };
  std::vector<Eigen::Vector3f> pts;
  for (double h = 0.3; h <= 1.5; h += 0.1) pts.emplace_back(-6.0, 0.0, -(road_up(6.0) + h));
  const std::size_t car_points = pts.size();
  for (double r = 40.0; r < 60.0; r += 0.5) pts.emplace_back(-r, 0.0, -road_up(r));
  GroundResult g;
  segment_ground(pts, GroundConfig{}, &g);
  for (std::size_t i = 0; i < car_points; ++i) {
    EXPECT_FALSE(g.is_ground[i]) << i;
    // The line at 6 m: the prior (−1.9) + 6/40 of the rise to the first ground bin (1.6 m).
    EXPECT_NEAR(g.height_above_ground[i], 0.3 + 0.1 * i, 0.03) << i;
  }
  for (std::size_t i = car_points; i < pts.size(); ++i) EXPECT_TRUE(g.is_ground[i]) << i;
}

TEST(Clustering, SeparatesObjectsAndKeepsASparseCarWhole) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> hag;
  // Car A at x ≈ 10 (dense), car B at x ≈ 30 seen as 3 rings 0.6 m apart, a wall too long to be an object.
  for (double x = 9; x <= 13; x += 0.1)
    for (double h = 0.4; h <= 1.4; h += 0.2) pts.emplace_back(x, 2.0, 1.9 - h), hag.push_back(h);
  for (double x = 28; x <= 32; x += 0.15)
    for (double h : {0.4, 1.0, 1.6}) pts.emplace_back(x, -3.0, 1.9 - h), hag.push_back(h);
  for (double x = -20; x <= 20; x += 0.2) pts.emplace_back(x, 10.0, 0.0), hag.push_back(1.9);
  std::vector<std::int32_t> of;
  std::vector<Cluster> clusters;
  cluster_points(pts, hag, nullptr, ClusterConfig{}, &of, &clusters);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].centroid_level.x(), 11.0, 0.05);
  EXPECT_NEAR(clusters[1].centroid_level.x(), 30.0, 0.1);
  EXPECT_EQ(of.back(), -1);  // the wall is longer than max_extent
}

/// A labelled cluster: the outline of a box from x0 to x1 (width 1.8 m, centred on y), as a lidar
/// would sample it every 0.1 m; `ends` says which short sides are seen (a side hidden by an
/// occlusion is not).
TrackedCluster box(double x0, double x1, double y, bool near_end, bool far_end, bool movable = true) {
  TrackedCluster t;
  for (double x = x0; x <= x1 + 1e-9; x += 0.1) {
    t.points_xy.emplace_back(x, y - 0.9);
    t.points_xy.emplace_back(x, y + 0.9);
  }
  for (double v = -0.9; v <= 0.9 + 1e-9; v += 0.1) {
    if (near_end) t.points_xy.emplace_back(x0, y + v);
    if (far_end) t.points_xy.emplace_back(x1, y + v);
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : t.points_xy) c += p.cast<double>();
  c /= static_cast<double>(t.points_xy.size());
  t.centroid_world = {c.x(), c.y(), 0.0};
  t.extent = x1 - x0;
  t.movable = movable;
  t.labelled = true;
  return t;
}

TEST(Clustering, LabelsKeepAPersonApartFromTheWallBesideHim) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> hag;
  std::vector<std::uint8_t> movable;
  for (double x = 0; x <= 6; x += 0.1)  // a low wall (static label), 6 m long
    for (double h = 0.3; h <= 1.2; h += 0.3) pts.emplace_back(x, 10.0, 1.9 - h), hag.push_back(h), movable.push_back(0);
  for (double a = 0; a < 6.28; a += 0.3)  // a person 0.35 m from it
    for (double h = 0.3; h <= 1.7; h += 0.2) pts.emplace_back(3.0 + 0.2 * std::cos(a), 9.45 + 0.2 * std::sin(a), 1.9 - h), hag.push_back(h), movable.push_back(1);
  std::vector<std::int32_t> of;
  std::vector<Cluster> clusters;
  cluster_points(pts, hag, nullptr, ClusterConfig{}, &of, &clusters);
  EXPECT_EQ(clusters.size(), 1u);  // without labels: one cluster
  cluster_points(pts, hag, &movable, ClusterConfig{}, &of, &clusters);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NE(of.front(), of.back());
  EXPECT_NEAR(clusters[of.back()].centroid_level.y(), 9.45, 0.05);
}

TEST(Clustering, MovableLowPointsBesideTheBodyJoinIt) {
  // A car's side at y = 0.95 (body 0.5–1.5 m above the ground) and, 0.1 m further out, its low
  // points (0.1 m up: ground removal took them for ground): outside the body's 0.25 m fine cells
  // but in its 0.4 m cells. Labelled car, they join it; labelled road, they do not.
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> hag;
  std::vector<std::uint8_t> movable;
  for (double x = 10.05; x < 14.0; x += 0.1) {
    for (double h = 0.5; h <= 1.5; h += 0.25) pts.emplace_back(x, 0.95, 1.9 - h), hag.push_back(h), movable.push_back(1);
  }
  const std::size_t body = pts.size();
  for (double x = 10.05; x < 14.0; x += 0.1) pts.emplace_back(x, 1.05, 1.8f), hag.push_back(0.1f), movable.push_back(1);
  const std::size_t low_car = pts.size();
  for (double x = 10.05; x < 14.0; x += 0.1) pts.emplace_back(x, 1.05, 1.8f), hag.push_back(0.1f), movable.push_back(0);
  std::vector<std::int32_t> of;
  std::vector<Cluster> clusters;
  cluster_points(pts, hag, &movable, ClusterConfig{}, &of, &clusters);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].points, low_car);
  for (std::size_t i = 0; i < low_car; ++i) ASSERT_EQ(of[i], 0) << i;
  for (std::size_t i = low_car; i < pts.size(); ++i) ASSERT_EQ(of[i], -1) << i;
  EXPECT_GT(body, 0u);
}

TEST(ClusterTracker, EstimatesTheSpeedOfAMovingCluster) {
  // Point-to-line registration recovers the motion exactly even though the box's sides slide
  // along themselves (the default point-to-point matching is biased there; see below).
  TrackerConfig config;
  config.icp_line_weight = 20.0;
  ClusterTracker tracker(config);
  std::vector<std::uint8_t> moving;
  for (int k = 0; k < 12; ++k) {
    const double x = 5.0 + 8.0 * 0.05 * k;  // 8 m/s along x
    moving = tracker.update(1000000 + 50000 * k, {box(x, x + 4.5, 1.0, true, true), box(20.0, 24.5, -3.0, true, true)});
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_NEAR(tracker.tracks()[0].speed, 8.0, 0.05);
  EXPECT_NEAR(tracker.tracks()[0].velocity.x(), 8.0, 1e-6);  // the centroid agrees here
  EXPECT_NEAR(tracker.tracks()[1].speed, 0.0, 1e-6);
  EXPECT_EQ(moving, (std::vector<std::uint8_t>{1, 0}));
}

TEST(ClusterTracker, PointToPointRegistrationStillSeesTheCarMove) {
  ClusterTracker tracker;
  std::vector<std::uint8_t> moving;
  for (int k = 0; k < 12; ++k) {
    const double x = 5.0 + 8.0 * 0.05 * k;
    moving = tracker.update(1000000 + 50000 * k, {box(x, x + 4.5, 1.0, true, true)});
  }
  EXPECT_GT(tracker.tracks()[0].speed, 5.0);  // biased low, well above the threshold
  EXPECT_LT(tracker.tracks()[0].speed, 8.5);
  EXPECT_EQ(moving, (std::vector<std::uint8_t>{1}));
}

TEST(ClusterTracker, AClusterGrowingOutOfOcclusionDoesNotMove) {
  // A parked car coming into view: its far end stays at x = 10 while more of it is seen each scan,
  // so its centroid moves at about 2 m/s but its points stay where they are.
  ClusterTracker tracker;
  std::vector<std::uint8_t> moving;
  for (int k = 0; k < 12; ++k) moving = tracker.update(50000 * (k + 1), {box(9.0 - 0.2 * k, 10.0, 0.0, false, true)});
  EXPECT_LT(tracker.tracks()[0].velocity.x(), -1.0);
  EXPECT_LT(tracker.tracks()[0].speed, 0.1);
  EXPECT_EQ(moving, (std::vector<std::uint8_t>{0}));
}

TEST(ClusterTracker, AStaleMotionDoesNotFeedItselfWhereTheSidesSlide) {
  // A parked car whose track believes it moves at 2 m/s along x (three registered positions 50 ms
  // apart) while its centroid stands still. Only its long sides are seen, so a registration
  // started from that motion would keep it (they slide along themselves): the start must be no
  // motion, because the centroid disagrees. The motion then decays to rest and never counts.
  const TrackedCluster car = box(10.0, 14.5, 0.0, false, false);
  Track stale;
  stale.id = 1;
  stale.stamps_us = {900000, 950000, 1000000};
  stale.positions.assign(3, car.centroid_world);
  stale.registered = {{-0.1, 0.0}, {0.0, 0.0}, {0.1, 0.0}};
  for (auto& r : stale.registered) r += car.centroid_world.head<2>();
  stale.last_points = car.points_xy;
  stale.motion = {2.0, 0.0};
  stale.speed = 2.0;
  stale.extent = car.extent;
  stale.velocity_valid = true;
  stale.labelled = true;
  stale.observations = 3;
  ClusterTracker tracker;
  tracker.restore({stale}, 2, 1000000);
  for (int k = 1; k <= 30; ++k) {
    EXPECT_EQ(tracker.update(1000000 + 50000 * k, {car}), (std::vector<std::uint8_t>{0})) << "scan " << k;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].speed, 0.0, 1e-6);
}

TEST(ClusterTracker, OdometryJitterDoesNotMakeAPersonMove) {
  // A standing person placed with an odometry that jitters by 3 cm per scan: over the first three
  // scans the points move 6 cm in 0.1 s (0.6 m/s, above moving_speed_small), but a velocity from
  // so short a history has a standard error of 0.42 m/s (position_noise / √Σ(t − t̄)²), so it is
  // not significant. Later fits see the scatter about the line and stay at rest.
  ClusterTracker tracker;
  const double jitter[] = {0.0, 0.03, 0.06, 0.03, 0.0, 0.03, 0.06, 0.03, 0.0, 0.03, 0.06, 0.03};
  for (int k = 0; k < 12; ++k) {
    const TrackedCluster person = box(5.0 + jitter[k], 5.5 + jitter[k], 0.0, true, true);
    EXPECT_EQ(tracker.update(50000 * (k + 1), {person}), (std::vector<std::uint8_t>{0})) << "scan " << k;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_LT(tracker.tracks()[0].speed, 0.3);
}

TEST(ClusterTracker, MotionLabelsMakeASlowStarterMove) {
  // A car pulling away at 0.6 m/s, under moving_speed: by its speed alone it never moves; with 3
  // of its ~110 points labelled moving-car (≥ label_motion_points and ≥ 1 %) it moves from its
  // first observation.
  ClusterTracker by_labels, by_speed;
  for (int k = 0; k < 12; ++k) {
    const double x = 5.0 + 0.6 * 0.05 * k;
    TrackedCluster car = box(x, x + 4.5, 1.0, true, true);
    EXPECT_EQ(by_speed.update(50000 * (k + 1), {car}), (std::vector<std::uint8_t>{0})) << "scan " << k;
    car.motion_labels = 3;
    EXPECT_EQ(by_labels.update(50000 * (k + 1), {car}), (std::vector<std::uint8_t>{1})) << "scan " << k;
  }
  EXPECT_FALSE(by_speed.motion_labels_seen());
  EXPECT_TRUE(by_labels.motion_labels_seen());
}

TEST(ClusterTracker, WithoutMotionLabelsFromALabellerThatGivesThemNothingMoves) {
  // The same 8 m/s car as above (moving by its speed alone), but beside it a car whose points
  // carry motion labels: the labeller gives them, and the first car's window of ≥ 100 labelled
  // points has none, so it is not moving (a parked car whose registration slides). The labelled
  // car is moving.
  ClusterTracker tracker;
  std::vector<std::uint8_t> moving;
  for (int k = 0; k < 12; ++k) {
    const double x = 5.0 + 8.0 * 0.05 * k;
    TrackedCluster other = box(30.0 + 0.05 * k, 34.5 + 0.05 * k, -6.0, true, true);
    other.motion_labels = 5;
    moving = tracker.update(1000000 + 50000 * k, {box(x, x + 4.5, 1.0, true, true), other});
    EXPECT_EQ(moving, (std::vector<std::uint8_t>{0, 1})) << "scan " << k;
  }
  EXPECT_GT(tracker.tracks()[0].speed, 5.0);  // its registration still sees it go
}

TEST(ClusterTracker, ANonMovableClusterNeverMoves) {
  ClusterTracker tracker;
  std::vector<std::uint8_t> moving;
  for (int k = 0; k < 12; ++k) moving = tracker.update(50000 * (k + 1), {box(0.4 * k, 0.4 * k + 2.0, 0.0, true, true, false)});
  EXPECT_EQ(moving, (std::vector<std::uint8_t>{0}));
}

TEST(Partition, MovingCarIsDynamicParkedCarSemiStaticGroundStatic) {
  World w;
  w.objects.push_back({{14, 5, 0}, {4.5, 1.8, 1.5}, {0, 0, 0}, 10});   // parked
  w.objects.push_back({{6, -4, 0}, {4.5, 1.8, 1.5}, {9, 0, 0}, 10});   // moving, labelled "car" (no motion label)
  // A building-labelled block, sampled at 0.3 m along its length (under cluster.cell_size).
  w.objects.push_back({{25, 14, 0}, {6.0, 1.0, 3.0}, {0, 0, 0}, 50});
  Partitioner partition(PartitionConfig{});
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> labels;
  std::vector<DynamicClass> classes;
  for (int k = 0; k < 15; ++k) {
    const double t = 0.05 * k;
    const Eigen::Vector3d sensor(5.0 * t, 0.0, 0.0);
    w.scan(t, sensor, &pts, &labels);
    PartitionScan scan;
    scan.stamp_us = 1547131046710002 + 50000 * k;
    scan.points_sensor = &pts;
    scan.labels = &labels;
    scan.T_world_sensor = Eigen::Translation3d(sensor) * Eigen::Isometry3d::Identity();
    DynamicFilterStats stats;
    partition.classify(scan, &classes, &stats);
    if (k < 14) continue;
    EXPECT_EQ(stats.clusters, 3u);
    EXPECT_EQ(stats.moving_clusters, 1u);
  }
  // Points in scan order: ground, then parked car, moving car, block.
  const std::size_t per_object = (pts.size() - std::count(labels.begin(), labels.end(), 40u)) / 3;
  const std::size_t first_object = pts.size() - 3 * per_object;
  // Ground is static, except right at the moving car's foot (points in its 0.25 m footprint cells
  // join it, as its wheels would).
  const Eigen::Vector3d car = w.objects[1].centre + w.objects[1].velocity * 0.05 * 14 - Eigen::Vector3d(5.0 * 0.05 * 14, 0, 0);
  std::size_t ground_dynamic = 0;
  for (std::size_t i = 0; i < first_object; ++i) {
    const Eigen::Vector2d d = (pts[i].cast<double>() - car).head<2>().cwiseAbs() - Eigen::Vector2d(2.25, 0.9);
    if (d.maxCoeff() > 0.36) {
      ASSERT_EQ(classes[i], DynamicClass::kStatic) << i;
    }
    ground_dynamic += classes[i] == DynamicClass::kDynamic;
  }
  EXPECT_LT(ground_dynamic, 200u);
  for (std::size_t i = first_object; i < first_object + per_object; ++i) ASSERT_EQ(classes[i], DynamicClass::kSemiStatic);
  for (std::size_t i = first_object + per_object; i < first_object + 2 * per_object; ++i) ASSERT_EQ(classes[i], DynamicClass::kDynamic);
  for (std::size_t i = first_object + 2 * per_object; i < pts.size(); ++i) ASSERT_EQ(classes[i], DynamicClass::kStatic);
}

TEST(Partition, ASlowStarterWithMotionLabelsIsDynamic) {
  // A car pulling away at 0.8 m/s (under moving_speed), every 25th point labelled moving-car, and
  // a parked car: the first is dynamic in every scan, the second semi-static.
  World w;
  w.objects.push_back({{12, 5, 0}, {4.5, 1.8, 1.5}, {0, 0, 0}, 10});
  w.objects.push_back({{10, -4, 0}, {4.5, 1.8, 1.5}, {0.8, 0, 0}, 10, 25});
  Partitioner partition(PartitionConfig{});
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> labels;
  std::vector<DynamicClass> classes;
  for (int k = 0; k < 10; ++k) {
    w.scan(0.05 * k, Eigen::Vector3d::Zero(), &pts, &labels);
    PartitionScan scan;
    scan.stamp_us = 1547131046710002 + 50000 * k;
    scan.points_sensor = &pts;
    scan.labels = &labels;
    partition.classify(scan, &classes);
    const std::size_t per_object = (pts.size() - std::count(labels.begin(), labels.end(), 40u)) / 2;
    const std::size_t first_object = pts.size() - 2 * per_object;
    for (std::size_t i = first_object; i < first_object + per_object; ++i) ASSERT_EQ(classes[i], DynamicClass::kSemiStatic) << k;
    for (std::size_t i = first_object + per_object; i < pts.size(); ++i) ASSERT_EQ(classes[i], DynamicClass::kDynamic) << k;
  }
}

TEST(Partition, TheGroundAndCanopyAroundAPersonDoNotOutvoteHim) {
  // A person (label 30) standing under a canopy (label 70, 3–4 m up) on ground labelled road:
  // the low ground points in his fine cells and the canopy over him join his cluster and
  // outnumber him, but only his body votes on movability, so his track is movable.
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::uint32_t> labels;
  for (double x = 7.0; x < 9.0; x += 0.02) {
    for (double y = -1.0; y < 1.0; y += 0.02) pts.emplace_back(x, y, 1.9f), labels.push_back(40);
  }
  for (double x = 8.0; x < 8.4; x += 0.05) {
    for (double y = 0.0; y < 0.4; y += 0.05) {
      for (double h = 3.0; h <= 4.0; h += 0.25) pts.emplace_back(x, y, 1.9 - h), labels.push_back(70);
    }
  }
  for (int j = 0; j <= 12; ++j) {
    for (double d : {0.1, 0.2, 0.3}) pts.emplace_back(8.0 + d, 0.2, 1.9 - (0.5 + 0.1 * j)), labels.push_back(30);
  }
  DynamicFilter filter(DynamicFilterConfig{});
  PartitionScan scan;
  scan.stamp_us = 1000000;
  scan.points_sensor = &pts;
  scan.labels = &labels;
  std::vector<std::uint8_t> moving;
  filter.process(scan, &moving);
  ASSERT_EQ(filter.clusters().size(), 1u);
  ASSERT_EQ(filter.tracker().tracks().size(), 1u);
  std::size_t person = 0, others = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (filter.cluster_of()[i] == 0) ++(labels[i] == 30 ? person : others);
  }
  EXPECT_EQ(person, 39u);
  EXPECT_GT(others, 2 * person);
  EXPECT_TRUE(filter.tracker().tracks()[0].movable);
}

TEST(Partition, SemanticFilterNeedsLabels) {
  Partitioner partition(PartitionConfig{});
  std::vector<Eigen::Vector3f> pts(10, Eigen::Vector3f(5, 0, 1.9f));
  std::vector<DynamicClass> classes;
  PartitionScan scan;
  scan.points_sensor = &pts;
  EXPECT_THROW(partition.classify(scan, &classes), InputError);
  std::vector<std::uint32_t> wrong(9, 40);
  scan.labels = &wrong;
  EXPECT_THROW(partition.classify(scan, &classes), InputError);
}

TEST(Partition, WithoutTheSemanticFilterNonMovingPointsAreStatic) {
  PartitionConfig config;
  config.semantic_filter = false;
  config.dynamic_filter = false;
  Partitioner partition(config);
  std::vector<Eigen::Vector3f> pts(3, Eigen::Vector3f(5, 0, 1.9f));
  std::vector<std::uint32_t> labels = {10, 252, 50};
  std::vector<DynamicClass> classes;
  PartitionScan scan;
  scan.points_sensor = &pts;
  scan.labels = &labels;
  partition.classify(scan, &classes);
  EXPECT_EQ(classes, std::vector<DynamicClass>(3, DynamicClass::kStatic));
}

}  // namespace
}  // namespace steadymap
