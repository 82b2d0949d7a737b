#include "steadymap/simulator/town.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "town_builder.h"

namespace steadymap::sim {
namespace detail {
namespace {

bool same_node(const GridNode& a, const GridNode& b) { return a[0] == b[0] && a[1] == b[1]; }

// True when the unit street na→nb lies on the straight run p→q (either direction).
bool on_run(const GridNode& p, const GridNode& q, const GridNode& na, const GridNode& nb) {
  auto inside = [&](const GridNode& n) {
    return n[0] >= std::min(p[0], q[0]) && n[0] <= std::max(p[0], q[0]) && n[1] >= std::min(p[1], q[1]) &&
           n[1] <= std::max(p[1], q[1]);
  };
  const bool straight = p[0] == q[0] || p[1] == q[1];
  return straight && inside(na) && inside(nb) && (p[0] == q[0] ? na[0] == p[0] && nb[0] == p[0] : na[1] == p[1] && nb[1] == p[1]);
}

void check_route(const TownConfig& cfg) {
  const int nx = static_cast<int>(cfg.block_x.size()) + 1, ny = static_cast<int>(cfg.block_y.size()) + 1;
  if (cfg.route.size() < 4) throw std::invalid_argument("town: the route needs at least 4 grid nodes");
  for (std::size_t k = 0; k < cfg.route.size(); ++k) {
    const GridNode& p = cfg.route[k];
    const GridNode& q = cfg.route[(k + 1) % cfg.route.size()];
    if (p[0] < 1 || p[0] > nx - 2 || p[1] < 1 || p[1] > ny - 2) {
      throw std::invalid_argument("town: route node " + std::to_string(k) + " is not an inner grid node");
    }
    if ((p[0] != q[0] && p[1] != q[1]) || same_node(p, q)) {
      throw std::invalid_argument("town: route nodes " + std::to_string(k) + " and " + std::to_string(k + 1) +
                                  " are not joined by one straight street");
    }
  }
}

}  // namespace

void build_streets(TownBuilder& b) {
  const TownConfig& cfg = b.cfg;
  const int nx = static_cast<int>(b.X.size()), ny = static_cast<int>(b.Y.size());
  auto add = [&](GridNode na, GridNode nb) {
    Street s;
    s.na = na;
    s.nb = nb;
    s.a = {b.X[na[0]], b.Y[na[1]]};
    s.b = {b.X[nb[0]], b.Y[nb[1]]};
    s.length = (s.b - s.a).norm();
    s.yaw = std::atan2(s.b.y() - s.a.y(), s.b.x() - s.a.x());
    for (std::size_t k = 0; k < cfg.route.size(); ++k) {
      s.on_route = s.on_route || on_run(cfg.route[k], cfg.route[(k + 1) % cfg.route.size()], na, nb);
    }
    for (const auto& run : cfg.sparse_streets) s.sparse = s.sparse || on_run(run[0], run[1], na, nb);
    for (int side = 0; side < 2; ++side) {
      s.parking[side] = b.rng.bernoulli(s.sparse ? cfg.open_land_parking_share : cfg.kerbside_parking_share);
      s.trees[side] = !s.sparse && b.rng.bernoulli(cfg.tree_lined_share);
      s.half[side] = cfg.lane_width + (s.parking[side] ? cfg.parking_lane_width : cfg.shoulder);
    }
    b.streets.push_back(s);
  };
  for (int j = 1; j < ny - 1; ++j)
    for (int i = 0; i < nx - 1; ++i) add({i, j}, {i + 1, j});
  for (int i = 1; i < nx - 1; ++i)
    for (int j = 0; j < ny - 1; ++j) add({i, j}, {i, j + 1});
}

void paint_ground(TownBuilder& b) {
  Ground& g = b.town.ground;
  for (const Block& blk : b.blocks) {
    if (blk.use != BlockUse::kParkingLot) continue;
    const Eigen::Vector2d c = 0.5 * (blk.inner_lo + blk.inner_hi), size = blk.inner_hi - blk.inner_lo;
    g.paint_rectangle(c, 0.0, size.x(), size.y(), GroundClass::kParking);
  }
  const double sw = b.cfg.sidewalk_width;
  for (const Street& s : b.streets) {
    const Eigen::Vector2d mid = 0.5 * (s.a + s.b);
    for (int side = 0; side < 2; ++side) {
      g.paint_rectangle(mid + (s.half[side] + 0.5 * sw) * s.normal(side), s.yaw, s.length + 2 * (b.max_half() + sw), sw,
                        GroundClass::kSidewalk);
    }
  }
  for (const Street& s : b.streets) {
    const Eigen::Vector2d mid = 0.5 * (s.a + s.b);
    const Eigen::Vector2d c = mid + 0.5 * (s.half[kLeft] - s.half[kRight]) * s.normal(kLeft);
    g.paint_rectangle(c, s.yaw, s.length + 2 * b.max_half(), s.half[kLeft] + s.half[kRight], GroundClass::kRoad);
  }
  for (const Street& s : b.streets) {  // dashed centre line
    for (double u = b.max_half() + 2.0; u + 3.0 < s.length - b.max_half() - 2.0; u += 9.0) {
      g.paint_rectangle(s.a + (u + 1.5) * s.dir(), s.yaw, 3.0, 0.26, GroundClass::kLaneMarking);
    }
  }
}

Frontage TownBuilder::frontage(const Block& blk, int edge) const {
  Frontage f;
  const Eigen::Vector2d lo = blk.inner_lo, hi = blk.inner_hi;
  switch (edge) {
    case 0: f = {lo, {0, 1}, {1, 0}, hi.y() - lo.y(), hi.x() - lo.x(), -1}; break;
    case 1: f = {{hi.x(), lo.y()}, {0, 1}, {-1, 0}, hi.y() - lo.y(), hi.x() - lo.x(), -1}; break;
    case 2: f = {lo, {1, 0}, {0, 1}, hi.x() - lo.x(), hi.y() - lo.y(), -1}; break;
    default: f = {{lo.x(), hi.y()}, {1, 0}, {0, -1}, hi.x() - lo.x(), hi.y() - lo.y(), -1}; break;
  }
  f.street = blk.street[edge];
  return f;
}

namespace {

int find_street(const TownBuilder& b, GridNode na, GridNode nb) {
  for (std::size_t k = 0; k < b.streets.size(); ++k) {
    if (same_node(b.streets[k].na, na) && same_node(b.streets[k].nb, nb)) return static_cast<int>(k);
  }
  return -1;
}

bool listed(const std::vector<GridNode>& list, int i, int j) {
  return std::any_of(list.begin(), list.end(), [&](const GridNode& n) { return n[0] == i && n[1] == j; });
}

void make_blocks(TownBuilder& b) {
  const double sw = b.cfg.sidewalk_width;
  for (int j = 0; j + 1 < static_cast<int>(b.Y.size()); ++j) {
    for (int i = 0; i + 1 < static_cast<int>(b.X.size()); ++i) {
      Block blk;
      blk.i = i;
      blk.j = j;
      blk.lo = {b.X[i], b.Y[j]};
      blk.hi = {b.X[i + 1], b.Y[j + 1]};
      blk.street[0] = find_street(b, {i, j}, {i, j + 1});          // block on its left
      blk.street[1] = find_street(b, {i + 1, j}, {i + 1, j + 1});  // on its right
      blk.street[2] = find_street(b, {i, j}, {i + 1, j});          // on its right
      blk.street[3] = find_street(b, {i, j + 1}, {i + 1, j + 1});  // on its left
      const int side[4] = {kLeft, kRight, kRight, kLeft};
      double m[4];
      bool sparse = false;
      for (int e = 0; e < 4; ++e) {
        const int s = blk.street[e];
        m[e] = s < 0 ? 0.0 : b.streets[s].half[side[e]] + sw;
        sparse = sparse || (s >= 0 && b.streets[s].sparse);
      }
      blk.inner_lo = blk.lo + Eigen::Vector2d(m[0], m[2]);
      blk.inner_hi = blk.hi - Eigen::Vector2d(m[1], m[3]);
      if (listed(b.cfg.parking_lot_blocks, i, j)) blk.use = BlockUse::kParkingLot;
      else if (sparse) blk.use = BlockUse::kField;
      else if (listed(b.cfg.park_blocks, i, j)) blk.use = BlockUse::kPark;
      b.blocks.push_back(blk);
    }
  }
}

void make_routes(TownBuilder& b) {
  Town& t = b.town;
  for (const GridNode& n : b.cfg.route) t.route_corners.emplace_back(b.X[n[0]], b.Y[n[1]]);
  t.route_junctions = t.route_corners;
  const double lane = 0.5 * b.cfg.lane_width;
  t.route = LoopPath::through(t.route_corners, lane, b.cfg.turn_radius_left, b.cfg.turn_radius_right);
  std::vector<Eigen::Vector2d> reversed(t.route_corners.rbegin(), t.route_corners.rend());
  t.oncoming = LoopPath::through(reversed, lane, b.cfg.turn_radius_left, b.cfg.turn_radius_right);
}

}  // namespace
}  // namespace detail

double Walkway::length() const {
  double s = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) s += (points[k] - points[k - 1]).norm();
  return s;
}

Eigen::Vector2d Walkway::at(double s, double lateral) const {
  if (points.empty()) return Eigen::Vector2d::Zero();
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector2d d = points[k] - points[k - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    if (s <= len || k + 1 == points.size()) {
      const Eigen::Vector2d u = d / len;
      return points[k - 1] + std::clamp(s, 0.0, len) * u + lateral * Eigen::Vector2d(u.y(), -u.x());  // left_of (path.h)
    }
    s -= len;
  }
  return points.back();
}

Town build_town(const TownConfig& cfg, std::uint64_t seed) {
  detail::check_route(cfg);
  Town town;
  town.config = cfg;
  detail::TownBuilder b(cfg, stream_seed(seed, kTownStream), &town);
  b.X = {0.0};
  for (double w : cfg.block_x) b.X.push_back(b.X.back() + w);
  b.Y = {0.0};
  for (double w : cfg.block_y) b.Y.push_back(b.Y.back() + w);
  town.min = Eigen::Vector2d(-cfg.margin, -cfg.margin);
  town.max = Eigen::Vector2d(b.X.back() + cfg.margin, b.Y.back() + cfg.margin);
  const Eigen::Vector2d size = town.max - town.min;
  town.ground = Ground(cfg.elevation, town.min, cfg.raster_cell, static_cast<int>(std::ceil(size.x() / cfg.raster_cell)),
                       static_cast<int>(std::ceil(size.y() / cfg.raster_cell)), cfg.kerb_height);
  town.T_utm_local = Eigen::Translation3d(cfg.utm_origin) * Eigen::AngleAxisd(cfg.rotation, Eigen::Vector3d::UnitZ());
  town.bend = StreetBend(cfg.bend, stream_seed(seed, kBendStream));
  detail::build_streets(b);
  detail::make_blocks(b);
  detail::paint_ground(b);
  town.ground.finish_painting();
  detail::make_routes(b);
  detail::add_street_furniture(b);
  detail::build_blocks(b);       // before the kerbside bays: driveways keep their kerb clear
  detail::add_kerbside_bays(b);
  for (std::size_t k = 0; k < town.bays.size(); ++k) town.bays[k].long_stay = b.rng.bernoulli(cfg.long_stay_share);
  detail::bend_town(b);
  return town;
}

}  // namespace steadymap::sim
