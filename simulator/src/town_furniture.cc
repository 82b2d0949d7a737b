// Street furniture (lamps, trees, signs), fences and kerbside parking bays.
#include <algorithm>
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {

void TownBuilder::tree(const Eigen::Vector2d& c) {
  const Surface trunk = surface(kitti::kTrunk);
  Surface crown = surface(kitti::kVegetation, kPorous);
  crown.object = trunk.object;
  const double g = ground_z(c);
  const double h = rng.uniform(2.0, 3.2), r = rng.uniform(1.8, 3.2), hh = rng.uniform(1.4, 2.6);
  town.primitives.push_back(make_cylinder(c, rng.uniform(0.13, 0.25), g - h - 0.5, g + 0.5, g, trunk));
  town.primitives.push_back(make_ellipsoid(c, g - h - 0.7 * hh, r, hh, g, crown));
}

void TownBuilder::fence(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double height) {
  const Eigen::Vector2d d = to - from;
  const double len = d.norm();
  if (len < 0.5) return;
  const Surface s = surface(kitti::kFence);
  // Pieces of at most 25 m follow the ground on slopes.
  const int n = static_cast<int>(std::ceil(len / 25.0));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d c = from + (k + 0.5) / n * d;
    box(c, std::atan2(d.y(), d.x()), len / n, 0.06, height, s);
  }
}

namespace {

bool near_junction(const Street& s, double u, double clearance) { return u < clearance || u > s.length - clearance; }

void add_lamps(TownBuilder& b, const Street& s) {
  const double spacing = s.sparse ? 60.0 : b.rng.uniform(27.0, 35.0);
  int side = b.rng.index(2);
  for (double u = b.rng.uniform(4.0, spacing); u < s.length; u += spacing) {
    if (near_junction(s, u, b.max_half() + 2.0)) continue;
    const Eigen::Vector2d n = s.normal(side);
    const Eigen::Vector2d c = s.a + u * s.dir() + (s.half[side] + 0.45) * n;
    const Surface surf = b.surface(kitti::kPole);
    b.pole(c, 0.09, 7.5, surf);
    const double g = b.ground_z(c);
    b.town.primitives.push_back(make_box(c - 0.8 * n, s.yaw + M_PI / 2, 1.6, 0.14, g - 7.6, g - 7.35, g, surf));
    side = 1 - side;
  }
}

void add_street_trees(TownBuilder& b, const Street& s) {
  for (int side = 0; side < 2; ++side) {
    if (!s.trees[side]) continue;
    for (double u = b.rng.uniform(3.0, 9.0); u < s.length; u += b.rng.uniform(9.0, 14.0)) {
      if (near_junction(s, u, b.max_half() + 4.0)) continue;
      b.tree(s.a + u * s.dir() + (s.half[side] + 1.5) * s.normal(side));
    }
  }
}

void add_sign(TownBuilder& b, const Eigen::Vector2d& c, double facing) {
  const Surface pole = b.surface(kitti::kPole);
  b.pole(c, 0.045, 2.6, pole);
  Surface board = b.surface(kitti::kTrafficSign);
  board.object = pole.object;
  const double g = b.ground_z(c);
  b.town.primitives.push_back(make_box(c, facing, 0.05, 0.75, g - 3.3, g - 2.55, g, board));
}

// Things at the back of the pavement that stay for years: street cabinets (0.9 × 0.4 × 1.2 m),
// post boxes, litter bins, and on the route a bus shelter (3–4 m long, 1.3 m deep, 2.4 m tall,
// closed at both ends by opaque advertising panels).
void add_pavement_objects(TownBuilder& b, const Street& s) {
  const double sw = b.cfg.sidewalk_width;
  auto place = [&](int side, double u, double from_kerb) -> Eigen::Vector2d { return s.a + u * s.dir() + (s.half[side] + from_kerb) * s.normal(side); };
  for (double u = b.rng.uniform(10.0, 60.0); u < s.length; u += b.rng.uniform(30.0, 80.0)) {
    if (near_junction(s, u, b.max_half() + 2.0)) continue;
    const int side = b.rng.index(2);
    const double r = b.rng.uniform();
    const Surface obj = b.surface(kitti::kOtherObject);
    if (r < 0.55) b.box(place(side, u, sw - 0.3), s.yaw, b.rng.uniform(0.6, 1.2), 0.4, b.rng.uniform(1.0, 1.4), obj);
    else if (r < 0.75) b.pole(place(side, u, 0.5), 0.25, 1.55, obj);
    else b.pole(place(side, u, 0.45), 0.3, 1.0, obj);
  }
  if (s.on_route && s.length > 50.0 && b.rng.bernoulli(0.6)) {
    const int side = b.rng.index(2);
    const double u = b.rng.uniform(20.0, s.length - 20.0), len = b.rng.uniform(3.0, 4.0), depth = 1.3;
    const Surface panel = b.surface(kitti::kOtherStructure);
    const Eigen::Vector2d n = s.normal(side), d = s.dir();
    const Eigen::Vector2d back = place(side, u, sw - 0.2);
    b.box(back, s.yaw, len, 0.06, 2.4, panel);
    for (double end : {-0.5 * len, 0.5 * len}) b.box(back + end * d - 0.5 * depth * n, s.yaw + M_PI / 2, depth, 0.08, 2.4, panel);
    const double g = b.ground_z(back);
    b.town.primitives.push_back(make_box(back - 0.5 * depth * n, s.yaw, len + 0.2, depth + 0.2, g - 2.55, g - 2.4, g, panel));
  }
}

// Bollards at a junction's corners, where the pavement meets the crossing.
void add_bollards(TownBuilder& b, const Eigen::Vector2d& node) {
  const double off = b.max_half() + 0.35;
  for (double qx : {-1.0, 1.0}) {
    for (double qy : {-1.0, 1.0}) {
      if (!b.rng.bernoulli(0.4)) continue;
      const Surface s = b.surface(kitti::kOtherObject);
      for (int k = 0, n = 2 + b.rng.index(3); k < n; ++k) {
        const Eigen::Vector2d c = node + Eigen::Vector2d(qx * (off + 1.2 * k), qy * off);
        b.pole(c, 0.1, 0.95, s);
      }
    }
  }
}

}  // namespace

void add_street_furniture(TownBuilder& b) {
  for (const Street& s : b.streets) {
    for (int side = 0; side < 2; ++side) {  // people walk along the middle of each sidewalk
      const Eigen::Vector2d off = (s.half[side] + 0.5 * b.cfg.sidewalk_width) * s.normal(side);
      const double clear = b.max_half() + b.cfg.sidewalk_width;
      if (s.length > 2 * clear + 5) {
        b.town.walkways.push_back(Walkway{{s.a + clear * s.dir() + off, s.b - clear * s.dir() + off}});
      }
    }
    add_lamps(b, s);
    add_street_trees(b, s);
    add_pavement_objects(b, s);
    if (!s.sparse && s.length > 60 && b.rng.bernoulli(0.5)) {  // a mid-street sign
      const int side = b.rng.index(2);
      add_sign(b, s.a + b.rng.uniform(20.0, s.length - 20.0) * s.dir() + (s.half[side] + 0.35) * s.normal(side), s.yaw);
    }
  }
  for (const Eigen::Vector2d& n : b.town.route_junctions) {  // one sign at a corner of every junction
    const double qx = b.rng.bernoulli(0.5) ? 1.0 : -1.0, qy = b.rng.bernoulli(0.5) ? 1.0 : -1.0;
    const double off = b.max_half() + 0.4;
    add_sign(b, n + Eigen::Vector2d(qx * off, qy * off), b.rng.bernoulli(0.5) ? 0.0 : M_PI / 2);
    add_bollards(b, n);
  }
}

// Kerbside spaces are not marked: cars stand nose to tail at irregular gaps, one space 5.2–7.0 m
// of kerb, none in front of a driveway or near a junction.
void add_kerbside_bays(TownBuilder& b) {
  for (std::size_t si = 0; si < b.streets.size(); ++si) {
    const Street& s = b.streets[si];
    for (int side = 0; side < 2; ++side) {
      if (!s.parking[side]) continue;
      const double clear = b.max_half() + 6.0;
      for (double u = clear + b.rng.uniform(0.0, 2.0);;) {
        const double bay = b.rng.uniform(5.2, 7.0);
        if (u + bay > s.length - clear) break;
        const bool blocked = std::any_of(b.kerb_gaps.begin(), b.kerb_gaps.end(), [&](const KerbGap& g) {
          return g.street == static_cast<int>(si) && g.side == side && g.u0 < u + bay && g.u1 > u;
        });
        if (!blocked) {
          ParkingBay p;
          p.centre = s.a + (u + 0.5 * bay) * s.dir() +
                     (b.cfg.lane_width + 0.5 * b.cfg.parking_lane_width) * s.normal(side);
          p.yaw = side == kLeft ? s.yaw : s.yaw + M_PI;  // parked facing the traffic of that side
          p.length = bay;
          p.width = b.cfg.parking_lane_width;
          p.kerbside = true;
          b.town.bays.push_back(p);
        }
        u += bay;
      }
    }
  }
}

}  // namespace steadymap::sim::detail
