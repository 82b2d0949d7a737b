// Known answers for the street bend (bend.h) and the pieces that carry a town through it: the map
// and its inverse, long boxes following a curve without slits, mapped driving lines and ground.
#include <gtest/gtest.h>

#include <cmath>

#include "steadymap/formats/core/pose.h"
#include "steadymap/simulator/bend.h"
#include "steadymap/simulator/ground.h"
#include "steadymap/simulator/path.h"
#include "steadymap/simulator/presets.h"
#include "steadymap/simulator/town.h"

namespace steadymap::sim {
namespace {

BendConfig strong_bend() {  // tighter than any preset's, so that the pieces are tested hard
  BendConfig c;
  c.waves = 2;
  c.max_slope = 0.3;
  c.wavelength_min = 80.0;
  c.wavelength_max = 120.0;
  return c;
}

bool inside(const Primitive& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - Eigen::Vector2d(p.cx, p.cy);
  const double u = d.x() * p.cos_yaw + d.y() * p.sin_yaw, v = -d.x() * p.sin_yaw + d.y() * p.cos_yaw;
  return std::abs(u) <= p.half_x + 1e-9 && std::abs(v) <= p.half_y + 1e-9;
}

}  // namespace

TEST(StreetBend, WithoutWavesItIsTheIdentity) {
  const StreetBend bend(BendConfig{}, 7);
  EXPECT_TRUE(bend.is_identity());
  EXPECT_EQ(bend.to_local({12.5, -3.0}), Eigen::Vector2d(12.5, -3.0));
  EXPECT_DOUBLE_EQ(bend.max_shear(), 0.0);
}

TEST(StreetBend, InverseAndJacobian) {
  const StreetBend bend(strong_bend(), 3);
  ASSERT_FALSE(bend.is_identity());
  EXPECT_GT(bend.max_shear(), 0.6) << "four waves, each sloping 0.15–0.3";
  EXPECT_LT(bend.max_shear(), 1.2);
  for (double x = -150; x <= 150; x += 37.3) {
    for (double y = -90; y <= 90; y += 23.9) {
      const Eigen::Vector2d p(x, y);
      EXPECT_LT((bend.to_grid(bend.to_local(p)) - p).norm(), 1e-8) << x << ", " << y;
      const double h = 1e-5;
      const Eigen::Matrix2d J = bend.jacobian(p);
      const Eigen::Vector2d dx = (bend.to_local(p + Eigen::Vector2d(h, 0)) - bend.to_local(p - Eigen::Vector2d(h, 0))) / (2 * h);
      const Eigen::Vector2d dy = (bend.to_local(p + Eigen::Vector2d(0, h)) - bend.to_local(p - Eigen::Vector2d(0, h))) / (2 * h);
      EXPECT_LT((J.col(0) - dx).norm(), 1e-6);
      EXPECT_LT((J.col(1) - dy).norm(), 1e-6);
      // A street along x moves only sideways: a point 1 m further along it lands 1 m further in x.
      EXPECT_NEAR((bend.to_local(p + Eigen::Vector2d(1, 0)) - bend.to_local(p)).x(), 1.0, 1e-12);
      EXPECT_NEAR((bend.to_local(p + Eigen::Vector2d(0, 1)) - bend.to_local(p)).y(), 1.0, 1e-12);
    }
  }
}

TEST(StreetBend, AConfigThatWouldFoldIsRejected) {
  BendConfig c = strong_bend();
  c.max_slope = 0.4;  // 2 × 0.4 ≥ 0.7
  EXPECT_THROW(StreetBend(c, 1), std::invalid_argument);
  c = strong_bend();
  c.wavelength_max = 10.0;  // below the minimum
  EXPECT_THROW(StreetBend(c, 1), std::invalid_argument);
}

TEST(StreetBend, ALongBoxFollowsTheCurveWithoutSlitsAndAShortOneMovesRigidly) {
  const StreetBend bend(strong_bend(), 11);
  Surface s;
  s.semantic = 50;
  const Primitive wall = make_box({20.0, 5.0}, 0.0, 60.0, 4.0, -6.0, 1.0, 0.0, s);
  std::vector<Primitive> pieces;
  bend_primitive(wall, bend, &pieces);
  ASSERT_EQ(pieces.size(), 8u) << "60 m in pieces of at most 8 m";
  for (const Primitive& p : pieces) {
    EXPECT_LE(2 * p.half_x, kMaxRigidLength + 0.5);
    EXPECT_DOUBLE_EQ(p.half_y, 2.0);
    EXPECT_EQ(p.z_top, wall.z_top);
    EXPECT_EQ(p.surface.semantic, 50);
  }
  // Every point of the wall's footprint lands inside a piece: along the centre line and along both
  // faces, joints included. Not quite to the faces (the map changes areas by 1 − f'g', up to ~9 %
  // here, while a piece keeps the wall's width) nor to the ends (the shear moves a face's end
  // along the street by f'·v; a piece's end stays square).
  int outside = 0;
  for (double u = -29.0; u <= 29.0; u += 0.05) {
    for (double v : {-1.8, -1.0, 0.0, 1.0, 1.8}) {
      const Eigen::Vector2d q = bend.to_local({20.0 + u, 5.0 + v});
      bool in = false;
      for (const Primitive& p : pieces) in = in || inside(p, q);
      outside += !in;
    }
  }
  EXPECT_EQ(outside, 0);
  // The bend is strong: the wall's two ends point in clearly different directions.
  const double turn = std::abs(wrap_angle(std::atan2(pieces.back().sin_yaw, pieces.back().cos_yaw) -
                                          std::atan2(pieces.front().sin_yaw, pieces.front().cos_yaw)));
  EXPECT_GT(turn, 0.05);

  // A box long across its street (x along the street, 15 m deep) stays whole, square to the street.
  const Primitive house = make_box({-10.0, 4.0}, 0.0, 6.0, 15.0, -8.0, 1.0, 0.0, s);
  std::vector<Primitive> whole;
  bend_primitive(house, bend, &whole);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_NEAR(std::atan2(whole[0].sin_yaw, whole[0].cos_yaw), bend.yaw_local({-10.0, 4.0}, 0.0), 1e-12);
  EXPECT_DOUBLE_EQ(whole[0].half_y, 7.5);

  const Primitive post = make_box({3.0, -2.0}, 0.3, 1.0, 0.2, -1.0, 0.5, 0.0, s);
  std::vector<Primitive> moved;
  bend_primitive(post, bend, &moved);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_LT((Eigen::Vector2d(moved[0].cx, moved[0].cy) - bend.to_local({3.0, -2.0})).norm(), 1e-12);
  EXPECT_NEAR(std::atan2(moved[0].sin_yaw, moved[0].cos_yaw), bend.yaw_local({3.0, -2.0}, 0.3), 1e-12);
  EXPECT_DOUBLE_EQ(moved[0].half_x, post.half_x);
}

TEST(StreetBend, AWallInPiecesKeepsOneWindowGridAndNoFalseEdges) {
  const StreetBend bend(preset_config("demo").town.bend, 5);
  Surface s;
  s.semantic = 50;
  s.flags = kWindows;
  const Primitive wall = make_box({40.0, -12.0}, 0.0, 40.0, 10.0, -12.0, 1.0, 0.0, s);
  std::vector<Primitive> pieces;
  bend_primitive(wall, bend, &pieces);
  ASSERT_EQ(pieces.size(), 5u);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    EXPECT_EQ((pieces[k].surface.flags & kJointLowX) != 0, k > 0) << k;
    EXPECT_EQ((pieces[k].surface.flags & kJointHighX) != 0, k + 1 < pieces.size()) << k;
  }
  // The window coordinate of a point of the wall's line is the unbent wall's, to the bend's
  // stretch (under 3 % here: at most ~0.1 m over a piece's half length, against bays of 2.4–4.2 m).
  for (double u = -19.5; u <= 19.5; u += 0.25) {
    const Eigen::Vector2d q = bend.to_local({40.0 + u, -12.0});
    int found = 0;
    for (const Primitive& p : pieces) {
      if (!inside(p, q)) continue;
      const double u_piece = (q - Eigen::Vector2d(p.cx, p.cy)).dot(Eigen::Vector2d(p.cos_yaw, p.sin_yaw));
      EXPECT_NEAR(u_piece + p.cx + p.cy + p.window_shift, u + wall.cx + wall.cy, 0.12) << u;
      ++found;
    }
    EXPECT_GE(found, 1) << u;
  }
}

TEST(LoopPath, MappedBySimilarityScalesLengthsAndCurvatures) {
  const LoopPath p = LoopPath::through({{0, 0}, {100, 0}, {100, 60}, {0, 60}}, 0.0, 5.0, 10.0, 0.05);
  const double theta = 0.4;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(theta).toRotationMatrix();
  auto similarity = [&](const Eigen::Vector2d& x) -> Eigen::Vector2d { return 2.0 * (R * x) + Eigen::Vector2d(5, -7); };
  const LoopPath q = p.mapped(similarity);
  // Arcs are sampled as 5 cm chords: the mapped lengths agree to the chords' 1e-6 relative error.
  EXPECT_NEAR(q.length(), 2.0 * p.length(), 1e-5 * p.length());
  ASSERT_EQ(q.turn_starts().size(), p.turn_starts().size());
  for (std::size_t k = 0; k < p.turn_starts().size(); ++k) EXPECT_NEAR(q.turn_starts()[k], 2.0 * p.turn_starts()[k], 1e-4);
  for (double s = 1.0; s < p.length() - 1.0; s += 3.7) {
    EXPECT_LT((q.at(2.0 * s).p - similarity(p.at(s).p)).norm(), 1e-3) << s;
    EXPECT_NEAR(wrap_angle(q.at(2.0 * s).heading - p.at(s).heading - theta), 0.0, 1e-4) << s;
  }
  // Mid-arc of the first (right) turn: radius 10 → 20.
  const double mid = p.turn_starts()[0] + 0.25 * M_PI * 10.0;
  EXPECT_NEAR(q.at(2.0 * mid).curvature, 0.05, 1e-3);
  EXPECT_NEAR(q.at(2.0 * 50.0).curvature, 0.0, 1e-6) << "mid-straight";
}

TEST(Ground, ResampledTakesTheClassWhereTheMapSends) {
  Ground g(ElevationModel{}, {0.0, 0.0}, 0.25, 200, 200, 0.12);
  g.paint_rectangle({20.0, 20.0}, 0.3, 12.0, 3.0, GroundClass::kSidewalk);
  g.finish_painting();
  const Eigen::Vector2d shift(3.0, -1.5);
  const Ground r = g.resampled({-5.0, -5.0}, 240, 240, [&](const Eigen::Vector2d& q) { return Eigen::Vector2d(q - shift); });
  int sidewalk = 0;
  for (double x = -4.9; x < 54.9; x += 0.25) {
    for (double y = -4.9; y < 54.9; y += 0.25) {
      // Sample at cell centres of r so the comparison is exact.
      const double cx = -5.0 + 0.25 * (std::floor((x + 5.0) / 0.25) + 0.5), cy = -5.0 + 0.25 * (std::floor((y + 5.0) / 0.25) + 0.5);
      EXPECT_EQ(r.at(cx, cy), g.at(cx - shift.x(), cy - shift.y()));
      sidewalk += r.at(cx, cy) == GroundClass::kSidewalk;
    }
  }
  EXPECT_NEAR(sidewalk * 0.0625, 36.0, 3.0) << "12 × 3 m painted";
}

TEST(Walkway, PointsAlongAPolyline) {
  const Walkway w{{{0, 0}, {10, 0}, {10, 5}}};
  EXPECT_DOUBLE_EQ(w.length(), 15.0);
  EXPECT_LT((w.at(4.0) - Eigen::Vector2d(4, 0)).norm(), 1e-12);
  EXPECT_LT((w.at(12.0) - Eigen::Vector2d(10, 2)).norm(), 1e-12);
  EXPECT_LT((w.at(4.0, 1.0) - Eigen::Vector2d(4, -1)).norm(), 1e-12) << "left of +x is −y (left_of, z down)";
  EXPECT_LT((w.at(99.0) - Eigen::Vector2d(10, 5)).norm(), 1e-12) << "clamped at the end";
}

TEST(Presets, StreetsCurveAndJunctionsMeetAtVariedAngles) {
  for (const char* name : {"demo", "paper"}) {
    SimulationConfig c = preset_config(name);
    const Town town = build_town(c.town, c.seed);
    const LoopPath& route = town.route;
    double min_turn = 1e9, max_turn = 0.0, max_bend_on_straights = 0.0;
    const std::vector<double>& starts = route.turn_starts();
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const double turn = std::abs(wrap_angle(route.at(starts[k] + 30.0).heading - route.at(starts[k] - 2.0).heading));
      min_turn = std::min(min_turn, turn);
      max_turn = std::max(max_turn, turn);
      const double next = k + 1 < starts.size() ? starts[k + 1] : starts[0] + route.length();
      for (double s = starts[k] + 30.0; s + 30.0 < next - 2.0; s += 5.0) {
        max_bend_on_straights = std::max(max_bend_on_straights, std::abs(wrap_angle(route.at(s + 30.0).heading - route.at(s).heading)));
      }
    }
    const double deg = 180.0 / M_PI;
    std::cout << name << ": turns " << min_turn * deg << "–" << max_turn * deg << " deg, most a street bends over 30 m "
              << max_bend_on_straights * deg << " deg\n";
    EXPECT_LT(min_turn * deg, 85.0) << name << ": some junction closer than a right angle";
    EXPECT_GT(max_turn * deg, 95.0) << name << ": some junction wider than a right angle";
    EXPECT_GT(min_turn * deg, 50.0) << name;
    EXPECT_LT(max_turn * deg, 130.0) << name;
    EXPECT_GT(max_bend_on_straights * deg, 3.0) << name << ": streets curve between junctions";
    // The same town unbent is the square grid (the check above can fail).
    c.town.bend = BendConfig{};
    const Town grid = build_town(c.town, c.seed);
    const double grid_turn = std::abs(wrap_angle(grid.route.at(grid.route.turn_starts()[0] + 30.0).heading -
                                                 grid.route.at(grid.route.turn_starts()[0] - 2.0).heading));
    EXPECT_NEAR(grid_turn * deg, 90.0, 1e-6) << name;
  }
}

}  // namespace steadymap::sim
