// Known answers for the ray caster's pieces: primitives, ground, grid, paths, UTM.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/simulator/ground.h"
#include "steadymap/simulator/path.h"
#include "steadymap/simulator/primitives.h"
#include "steadymap/simulator/rng.h"
#include "steadymap/simulator/scene_grid.h"
#include "steadymap/simulator/utm.h"

namespace steadymap::sim {
namespace {

Ray ray(Eigen::Vector3d o, Eigen::Vector3d d) { return {o, d.normalized()}; }

Surface surf(std::uint16_t id) {
  Surface s;
  s.semantic = id;
  s.object = id;
  return s;
}

TEST(Primitives, BoxHitDistanceNormalAndEdge) {
  // 4 × 2 m box centred at (10, 0), rotated 90°: it spans x 9…11, y −2…2, z −3…0 (z down).
  const Primitive box = make_box({10, 0}, M_PI / 2, 4.0, 2.0, -3.0, 0.0, 0.0, surf(50));
  RayHit hit;
  ASSERT_TRUE(intersect(box, ray({0, 0, -1}, {1, 0, 0}), 100.0, 1, &hit));
  EXPECT_NEAR(hit.t, 9.0, 1e-9);
  EXPECT_NEAR(hit.normal.x(), -1.0, 1e-9);
  EXPECT_NEAR(hit.edge_distance, 1.0, 1e-9);  // 1 m below the top, 2 m from the sides
  EXPECT_EQ(hit.surface.semantic, 50);
  EXPECT_FALSE(intersect(box, ray({0, 0, -1}, {1, 0, 0}), 8.5, 1, &hit)) << "beyond t_max";
  EXPECT_FALSE(intersect(box, ray({0, 0, -4}, {1, 0, 0}), 100.0, 1, &hit)) << "passes over the top";
  EXPECT_FALSE(intersect(box, ray({0, 3, -1}, {1, 0, 0}), 100.0, 1, &hit)) << "passes beside";
  ASSERT_TRUE(intersect(box, ray({10, 0, -10}, {0, 0, 1}), 100.0, 1, &hit));
  EXPECT_NEAR(hit.t, 7.0, 1e-9) << "straight down onto the roof";
  EXPECT_NEAR(hit.normal.z(), -1.0, 1e-9);
}

TEST(Primitives, ProfiledBoxHitsItsRakedFaceAndItsSides) {
  // A ridge 4 m long (x 8…12 at yaw 0), 2 m wide, ground z = 0: vertical end faces 1 m tall, then
  // 45° slopes up to a ridge 3 m high over x = 10. Profile about the centre, counter-clockwise:
  // (−2, 0) (2, 0) (2, 1) (0, 3) (−2, 1).
  const Primitive wedge = make_profiled_box({10, 0}, 0.0, 2.0, {{-2, 0}, {2, 0}, {2, 1}, {0, 3}, {-2, 1}}, 0.0, surf(10));
  RayHit hit;
  ASSERT_TRUE(intersect(wedge, ray({0, 0, -0.5}, {1, 0, 0}), 100.0, 1, &hit));  // h = 0.5: the rear face
  EXPECT_NEAR(hit.t, 8.0, 1e-9);
  EXPECT_NEAR(hit.normal.x(), -1.0, 1e-9);
  EXPECT_NEAR(hit.edge_distance, 0.5 / std::sqrt(2.0), 1e-9);  // nearest: the slope's line, then the bottom
  ASSERT_TRUE(intersect(wedge, ray({0, 0, -2}, {1, 0, 0}), 100.0, 1, &hit));  // h = 2: the 45° rear slope
  EXPECT_NEAR(hit.t, 9.0, 1e-9);
  EXPECT_NEAR(hit.normal.x(), -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(hit.normal.z(), -std::sqrt(0.5), 1e-9) << "z down: the slope faces up and back";
  ASSERT_TRUE(intersect(wedge, ray({10.5, -5, -0.5}, {0, 1, 0}), 100.0, 1, &hit));  // from the side
  EXPECT_NEAR(hit.t, 4.0, 1e-9);
  EXPECT_NEAR(hit.normal.y(), -1.0, 1e-9);
  ASSERT_TRUE(intersect(wedge, ray({0, 0, -2.9}, {1, 0, 0}), 100.0, 1, &hit));
  EXPECT_NEAR(hit.t, 9.9, 1e-9) << "h = 2.9: just below the ridge";
  EXPECT_FALSE(intersect(wedge, ray({0, 0, -3.1}, {1, 0, 0}), 100.0, 1, &hit)) << "over the ridge";
  ASSERT_TRUE(intersect(wedge, ray({10, 0, -10}, {0, 0, 1}), 100.0, 1, &hit));
  EXPECT_NEAR(hit.t, 7.0, 1e-9) << "straight down onto the ridge";
  EXPECT_THROW(make_profiled_box({0, 0}, 0.0, 2.0, {{-2, 0}, {0, 3}, {2, 0}}, 0.0, surf(10)), std::invalid_argument)
      << "clockwise";
}

TEST(Primitives, CylinderSideAndTop) {
  const Primitive pole = make_cylinder({5, 0}, 0.5, -4.0, 0.0, 0.0, surf(80));
  RayHit hit;
  ASSERT_TRUE(intersect(pole, ray({0, 0, -1}, {1, 0, 0}), 100, 1, &hit));
  EXPECT_NEAR(hit.t, 4.5, 1e-9);
  ASSERT_TRUE(intersect(pole, ray({5, 0.2, -10}, {0, 0, 1}), 100, 1, &hit));
  EXPECT_NEAR(hit.t, 6.0, 1e-9);
  EXPECT_FALSE(intersect(pole, ray({0, 0.6, -1}, {1, 0, 0}), 100, 1, &hit));
}

TEST(Primitives, EllipsoidSolid) {
  // Horizontal radius 2, vertical half-height 1, centre (10, 0, −5).
  const Primitive crown = make_ellipsoid({10, 0}, -5.0, 2.0, 1.0, 0.0, surf(70));
  RayHit hit;
  ASSERT_TRUE(intersect(crown, ray({0, 0, -5}, {1, 0, 0}), 100, 1, &hit));
  EXPECT_NEAR(hit.t, 8.0, 1e-9);
  ASSERT_TRUE(intersect(crown, ray({10, 0, 0}, {0, 0, -1}), 100, 1, &hit));
  EXPECT_NEAR(hit.t, 4.0, 1e-9);
}

TEST(Ground, FlatAndTiltedPlanesAreHitExactly) {
  ElevationModel flat;
  Ground g(flat, {-50, -50}, 0.25, 400, 400, 0.12);
  g.finish_painting();
  RayHit hit;
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, 0.2).normalized();
  ASSERT_TRUE(g.cast({{0, 0, -2}, d}, 100, &hit));
  EXPECT_NEAR(hit.t, 2.0 / d.z(), 1e-6);
  EXPECT_EQ(hit.surface.semantic, 72) << "terrain where nothing is painted";
  EXPECT_FALSE(g.cast({{0, 0, -2}, Eigen::Vector3d(1, 0, -0.1).normalized()}, 100, &hit)) << "upwards: sky";

  ElevationModel ramp;
  ramp.ramp_origin = {5, 0};
  ramp.ramp_length = 20;
  ramp.ramp_rise = 2.0;
  Ground r(ramp, {-50, -50}, 0.25, 400, 400, 0.12);
  r.finish_painting();
  ASSERT_TRUE(r.cast({{0, 0, -2}, d}, 100, &hit));
  const Eigen::Vector3d p = Eigen::Vector3d(0, 0, -2) + hit.t * d;
  EXPECT_NEAR(p.z(), -ramp.elevation(p.x(), p.y()), 1e-6) << "the hit lies on the ramp's surface";
  EXPECT_LT(hit.t, 2.0 / d.z()) << "the ramp rises towards the ray";
}

TEST(Ground, KerbRaisesSidewalks) {
  Ground g(ElevationModel{}, {-50, -50}, 0.25, 400, 400, 0.12);
  g.paint_rectangle({10, 0}, 0.0, 4.0, 20.0, GroundClass::kSidewalk);  // x 8…12
  g.finish_painting();
  RayHit hit;
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, 0.2).normalized();  // would reach z = 0 at x = 10
  ASSERT_TRUE(g.cast({{0, 0, -2}, d}, 100, &hit));
  const Eigen::Vector3d p = Eigen::Vector3d(0, 0, -2) + hit.t * d;
  EXPECT_EQ(hit.surface.semantic, 48);
  EXPECT_NEAR(p.z(), -0.12, 1e-6) << "on top of the 12 cm kerb";
  // A ray that would land on the base surface 0.3 m into the sidewalk meets the kerb's face.
  const Eigen::Vector3d d2 = Eigen::Vector3d(1, 0, 2.0 / 8.3).normalized();
  ASSERT_TRUE(g.cast({{0, 0, -2}, d2}, 100, &hit));
  const Eigen::Vector3d q = Eigen::Vector3d(0, 0, -2) + hit.t * d2;
  EXPECT_EQ(hit.surface.semantic, 48);
  EXPECT_GE(q.x(), 7.99);
  EXPECT_LE(q.x(), 8.2);
  EXPECT_NEAR(hit.normal.x(), -1.0, 1e-9) << "a vertical face";
}

TEST(SceneGrid, AgreesWithBruteForce) {
  Rng rng(7);
  std::vector<Primitive> prims;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector2d c(rng.uniform(-60, 60), rng.uniform(-60, 60));
    const double h = rng.uniform(1, 12);
    if (i % 3 == 0) prims.push_back(make_cylinder(c, rng.uniform(0.1, 1.0), -h, 0.5, 0.0, surf(static_cast<std::uint16_t>(i))));
    else prims.push_back(make_box(c, rng.uniform(0, 3), rng.uniform(0.5, 15), rng.uniform(0.5, 8), -h, 0.5, 0.0, surf(static_cast<std::uint16_t>(i))));
  }
  const SceneGrid grid(prims, 2.0);
  CastScratch scratch;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = ray({rng.uniform(-40, 40), rng.uniform(-40, 40), -rng.uniform(0.5, 3)},
                      {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.3, 0.3)});
    RayHit a, b;
    double best = 80.0;
    bool brute = false;
    for (const Primitive& p : prims) {
      if (intersect(p, r, best, 1, &b)) {
        best = b.t;
        brute = true;
      }
    }
    const bool fast = grid.cast(r, 80.0, 1, scratch, &a);
    ASSERT_EQ(fast, brute) << "ray " << k;
    if (fast) {
      ASSERT_NEAR(a.t, best, 1e-9) << "ray " << k;
    }
  }
}

TEST(LoopPath, RoundedRectangle) {
  // 100 × 60 m rectangle driven clockwise seen from above (north, east, south, west): four right
  // turns of radius 10, no lane offset. Length = perimeter − 8r + 2πr.
  const LoopPath p = LoopPath::through({{0, 0}, {100, 0}, {100, 60}, {0, 60}}, 0.0, 5.0, 10.0, 0.01);
  EXPECT_NEAR(p.length(), 320.0 - 80.0 + 2 * M_PI * 10.0, 1e-6);
  EXPECT_EQ(p.turn_starts().size(), 4u);
  EXPECT_GT(p.at(p.turn_starts()[0] + 1.0).curvature, 0.0) << "right turns have positive curvature";
  // Continuity: consecutive samples 1 cm apart.
  for (double s = 0; s < p.length(); s += 0.37) {
    EXPECT_NEAR((p.at(s + 0.01).p - p.at(s).p).norm(), 0.01, 1e-4) << "at s = " << s;
  }
  // With a 2 m offset to the left the clockwise loop is 2 m outside: longer by 2π·2 … no, the arcs
  // shrink: left of a right-turning path is the outside, radii stay, straights grow by 2·2 each.
  const LoopPath q = LoopPath::through({{0, 0}, {100, 0}, {100, 60}, {0, 60}}, 2.0, 5.0, 10.0, 0.01);
  EXPECT_NEAR(q.length(), p.length() + 16.0, 1e-6);
  EXPECT_NEAR(q.at(0.0).p.y(), -2.0, 1e-6) << "heading north, left is west (−y)";
}

TEST(Utm, MatchesARealInsRow) {
  // 0001547213094015673,INS_SOLUTION_GOOD,51.760642,-1.260381,…,5735848.358489,620057.410348,…
  const LatLon ll = utm_to_latlon({5735848.358489, 620057.410348}, 30);
  EXPECT_NEAR(ll.lat_deg, 51.760642, 2e-6);
  EXPECT_NEAR(ll.lon_deg, -1.260381, 2e-6);
  const Utm back = latlon_to_utm(ll, 30);
  EXPECT_NEAR(back.northing, 5735848.358489, 1e-3);
  EXPECT_NEAR(back.easting, 620057.410348, 1e-3);
}

TEST(Rng, StreamsAreIndependentOfOrder) {
  Rng a(stream_seed(1, kScanStream, 0, 5)), b(stream_seed(1, kScanStream, 0, 5)), c(stream_seed(1, kScanStream, 0, 6));
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Rng n(3);
  double sum = 0, sq = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = n.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sq / 20000, 1.0, 0.05);
}

}  // namespace
}  // namespace steadymap::sim
