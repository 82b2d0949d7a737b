#pragma once
// Internal: the state shared by the steps that build a town (streets, ground paint, furniture,
// blocks, parking). Frame G throughout (the straight grid, z down); bend_town carries the result
// into frame L at the end.
#include <vector>

#include "steadymap/simulator/rng.h"
#include "steadymap/simulator/semantic.h"
#include "steadymap/simulator/town.h"

namespace steadymap::sim::detail {

enum Side { kLeft = 0, kRight = 1 };

/// One street between two neighbouring grid nodes; sides are seen from a towards b.
struct Street {
  GridNode na{0, 0}, nb{0, 0};
  Eigen::Vector2d a{0.0, 0.0}, b{0.0, 0.0};
  double yaw = 0.0, length = 0.0;
  double half[2] = {4.0, 4.0};       ///< m, road half width on each side
  bool parking[2] = {false, false};  ///< kerbside parking lane on that side
  bool trees[2] = {false, false};
  bool sparse = false, on_route = false;
  Eigen::Vector2d dir() const { return (b - a) / length; }
  /// Unit normal pointing to that side.
  Eigen::Vector2d normal(int side) const { return side == kLeft ? left_of(yaw) : -left_of(yaw); }
};

enum class BlockUse { kBuildings, kParkingLot, kPark, kField };

/// Edge e of a block: 0 x_lo, 1 x_hi, 2 y_lo, 3 y_hi.
struct Block {
  int i = 0, j = 0;
  Eigen::Vector2d lo{0.0, 0.0}, hi{0.0, 0.0};              ///< grid cell
  Eigen::Vector2d inner_lo{0.0, 0.0}, inner_hi{0.0, 0.0};  ///< land behind the sidewalks
  BlockUse use = BlockUse::kBuildings;
  int street[4] = {-1, -1, -1, -1};  ///< street along each edge, −1 at the town's edge
};

/// A block edge as a frontage line: from `start` along `along` for `length`, land on `inward`.
struct Frontage {
  Eigen::Vector2d start{0.0, 0.0}, along{1.0, 0.0}, inward{0.0, 1.0};
  double length = 0.0, depth = 0.0;  ///< m, along the edge and into the block
  int street = -1;
};

/// A stretch of kerb where no one parks (a dropped kerb in front of a driveway): street, side and
/// the span along the street (m from its node a).
struct KerbGap {
  int street = -1;
  int side = kLeft;
  double u0 = 0.0, u1 = 0.0;
};

struct TownBuilder {
  TownBuilder(const TownConfig& c, std::uint64_t seed, Town* t) : cfg(c), rng(seed), town(*t) {}
  const TownConfig& cfg;
  Rng rng;
  Town& town;
  std::vector<double> X, Y;  ///< grid line positions
  std::vector<Street> streets;
  std::vector<Block> blocks;
  std::vector<KerbGap> kerb_gaps;
  std::uint32_t next_object = 1;

  double max_half() const { return cfg.lane_width + cfg.parking_lane_width; }
  /// z of the ground under p (frame G) where p ends up once the town is bent.
  double ground_z(const Eigen::Vector2d& p_grid) const {
    const Eigen::Vector2d p = town.bend.to_local(p_grid);
    return town.ground.base_z(p.x(), p.y());
  }
  /// A static surface with a fresh object id.
  Surface surface(std::uint16_t semantic, std::uint8_t flags = 0) {
    Surface s;
    s.semantic = semantic;
    s.reflectivity = kitti::reflectivity(semantic);
    s.flags = flags;
    s.object = next_object++;
    return s;
  }
  /// A box standing on the ground (embedded 1 m) of that height.
  void box(const Eigen::Vector2d& c, double yaw, double length, double width, double height, const Surface& s,
           double base = 0.0) {
    const double g = ground_z(c);
    town.primitives.push_back(make_box(c, yaw, length, width, g - base - height, g - base + (base > 0 ? 0.0 : 1.0),
                                       g, s));
  }
  void pole(const Eigen::Vector2d& c, double radius, double height, const Surface& s) {
    const double g = ground_z(c);
    town.primitives.push_back(make_cylinder(c, radius, g - height, g + 0.5, g, s));
  }
  /// A box on a frontage from u0 to u1 along it and w0 to w1 into the block (m from the back of
  /// the pavement), `height` tall, its base `lift` above the ground (0: standing on it).
  void frontage_box(const Frontage& f, double u0, double u1, double w0, double w1, double height, const Surface& s,
                    double lift = 0.0);
  /// No kerbside parking in front of u0…u1 of the frontage (on its street's side).
  void add_kerb_gap(const Frontage& f, double u0, double u1);
  void tree(const Eigen::Vector2d& c);
  void fence(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double height);
  Frontage frontage(const Block& b, int edge) const;
};

void build_streets(TownBuilder& b);
void paint_ground(TownBuilder& b);
void add_street_furniture(TownBuilder& b);
void add_kerbside_bays(TownBuilder& b);
void build_blocks(TownBuilder& b);
/// What a building on a frontage may be: houses (a terrace or a semi-detached pair) or any use.
enum class BuildingKind { kHouses, kAny };
/// One building on a frontage from u to u + width along it, its street face `setback` behind the
/// pavement (town_facades.cc): houses, shops or flats with what stands out of their walls.
void building(TownBuilder& b, const Frontage& f, double u, double width, double setback, double depth,
              BuildingKind kind);
void build_parking_lot(TownBuilder& b, const Block& block);
/// Carries everything built in frame G into frame L through town.bend (town_bend.cc).
void bend_town(TownBuilder& b);

}  // namespace steadymap::sim::detail
