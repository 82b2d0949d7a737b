#pragma once
// The simulated town. Frame L ("local"): x and y horizontal, z DOWN, metres; L is a NED frame
// rotated by `rotation` about z and shifted to `utm_origin`, so T_utm_local maps L into UTM
// north-east-down (zone 30U, Oxford). The town is laid out in frame G on a grid of blocks and then
// bent into L (bend.h): streets curve and junctions meet at angles other than 90°. Streets run
// along the lines of the grid; the route
// is a loop through grid nodes, every street off it is a branch (inner streets, or stubs that end
// at the edge of the town). Blocks hold buildings, a parking lot, a park or an open field; the
// streets along open land (fields, allotments) are the "sparse" stretches: hedges, gates, sheds
// and field boundaries, few parked cars, far less to see than in a built-up street.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/simulator/bend.h"
#include "steadymap/simulator/ground.h"
#include "steadymap/simulator/path.h"
#include "steadymap/simulator/primitives.h"

namespace steadymap::sim {

using GridNode = std::array<int, 2>;  ///< (i, j): grid line i along x, line j along y

struct TownConfig {
  std::vector<double> block_x = {45, 85, 40};   ///< m, block sizes along x of G (grid lines between them)
  std::vector<double> block_y = {40, 55, 40};   ///< m, block sizes along y of G
  std::vector<GridNode> route = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};  ///< loop nodes in driving order
  std::vector<GridNode> parking_lot_blocks = {{1, 1}};  ///< blocks (i, j) that are parking lots
  std::vector<GridNode> park_blocks = {};               ///< blocks that are parks (trees on terrain)
  /// Streets (from node, to node) with open fields on both sides: sparse static features.
  std::vector<std::array<GridNode, 2>> sparse_streets = {{GridNode{1, 2}, GridNode{2, 2}}};
  double lane_width = 3.5;               ///< m, one traffic lane
  double parking_lane_width = 2.3;       ///< m, kerbside parking lane
  double shoulder = 0.5;                 ///< m, road beyond the lane where there is no parking lane
  double sidewalk_width = 2.5;           ///< m
  double kerb_height = 0.12;             ///< m, sidewalks stand this much above the road
  double kerbside_parking_share = 0.5;   ///< share of street sides (branches and route) with kerbside bays
  /// Share of the sides of streets along open land with kerbside bays: no homes or shops there to
  /// park for, so far fewer than along built-up streets.
  double open_land_parking_share = 0.25;
  double tree_lined_share = 0.5;         ///< share of street sides with a row of trees
  double building_height_min = 5.0;      ///< m
  double building_height_max = 17.0;     ///< m
  double long_stay_share = 0.25;         ///< share of bays that hold a long-stay vehicle (there on most days)
  double turn_radius_left = 10.0;        ///< m, driving line radius of left turns (UK: the near kerb)
  double turn_radius_right = 14.0;      ///< m, of right turns
  double margin = 40.0;                  ///< m of terrain around the grid
  ElevationModel elevation;              ///< ground shape (defaults: flat)
  double rotation = 0.37;                ///< rad, yaw of L's x axis in UTM (from north towards east)
  Eigen::Vector3d utm_origin{5735790.0, 619990.0, -108.0};  ///< UTM northing, easting, down of L's origin
  double raster_cell = 0.25;             ///< m, ground class raster
  BendConfig bend;                       ///< how the grid is bent into frame L (default: not at all)
};

/// A parking space: where a parked vehicle may stand on some days.
struct ParkingBay {
  Eigen::Vector2d centre{0.0, 0.0};  ///< m, frame L
  double yaw = 0.0;                  ///< rad, along the bay's length
  double length = 6.0;               ///< m
  double width = 2.3;                ///< m
  bool kerbside = false;             ///< along a street (true) or in a lot (false)
  bool long_stay = false;            ///< holds the same vehicle on most days
};

/// A line along a sidewalk people walk along: a polyline in frame L.
struct Walkway {
  std::vector<Eigen::Vector2d> points;
  double length() const;
  /// The point `s` m along the line (clamped to its ends), shifted `lateral` m to its left (left_of, path.h).
  Eigen::Vector2d at(double s, double lateral = 0.0) const;
};

struct Town {
  TownConfig config;
  Ground ground;
  std::vector<Primitive> primitives;      ///< the static world (frame L)
  std::vector<ParkingBay> bays;
  std::vector<Walkway> walkways;
  std::vector<Eigen::Vector2d> route_corners;  ///< the route's grid nodes, in frame L
  std::vector<Eigen::Vector2d> route_junctions;  ///< nodes of the route where branches join (frame L)
  LoopPath route;       ///< the ego lane (left of the centre line: the UK drives on the left)
  LoopPath oncoming;    ///< the opposite lane, driven the other way round
  StreetBend bend;      ///< frame G (the straight grid the town was laid out on) → frame L
  Eigen::Isometry3d T_utm_local = Eigen::Isometry3d::Identity();
  Eigen::Vector2d min{0.0, 0.0}, max{0.0, 0.0};  ///< m, extent of the town in L
};

/// Builds the town; the same config and seed give the same town. Throws std::invalid_argument on
/// a route that is not a loop of grid nodes joined by straight streets.
Town build_town(const TownConfig& config, std::uint64_t seed);

}  // namespace steadymap::sim
