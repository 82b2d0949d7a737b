// The last step of building a town: everything laid out on the straight grid of frame G is carried
// into frame L through the town's StreetBend (bend.h): the solids (bend_primitive), the bays, the
// ground raster (resampled), the driving lines (mapped and resampled by their new arc length) and
// the walkways (densified, then mapped).
#include <algorithm>
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {
namespace {

constexpr double kWalkwayStep = 4.0;  ///< m between the points of a mapped walkway

}  // namespace

void bend_town(TownBuilder& b) {
  Town& town = b.town;
  const StreetBend& bend = town.bend;
  if (bend.is_identity()) return;
  auto to_local = [&](const Eigen::Vector2d& p) { return bend.to_local(p); };

  std::vector<Primitive> primitives;
  primitives.reserve(town.primitives.size() + town.primitives.size() / 4);
  for (const Primitive& p : town.primitives) bend_primitive(p, bend, &primitives);
  town.primitives = std::move(primitives);

  for (ParkingBay& bay : town.bays) {
    bay.yaw = bend.yaw_local(bay.centre, bay.yaw);
    bay.centre = bend.to_local(bay.centre);
  }
  for (Walkway& w : town.walkways) {
    Walkway dense;
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      const Eigen::Vector2d a = w.points[k], d = w.points[k + 1] - a;
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / kWalkwayStep)));
      for (int i = 0; i < n; ++i) dense.points.push_back(to_local(a + (static_cast<double>(i) / n) * d));
    }
    if (!w.points.empty()) dense.points.push_back(to_local(w.points.back()));
    w = std::move(dense);
  }
  for (Eigen::Vector2d& c : town.route_corners) c = to_local(c);
  for (Eigen::Vector2d& c : town.route_junctions) c = to_local(c);
  town.route = town.route.mapped(to_local);
  town.oncoming = town.oncoming.mapped(to_local);

  // The ground raster over the box that holds the bent extent of the grid's.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  const Eigen::Vector2d size = town.max - town.min;
  const int steps = static_cast<int>(std::ceil(std::max(size.x(), size.y()) / 2.0));
  for (int k = 0; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(town.min.x() + f * size.x(), town.min.y()),
                                     Eigen::Vector2d(town.min.x() + f * size.x(), town.max.y()),
                                     Eigen::Vector2d(town.min.x(), town.min.y() + f * size.y()),
                                     Eigen::Vector2d(town.max.x(), town.min.y() + f * size.y())}) {
      const Eigen::Vector2d q = to_local(p);
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  const double cell = town.ground.cell();
  const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)), rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell));
  Eigen::Vector2d previous = bend.to_grid(lo);  // cells are visited in order: start from the last answer
  town.ground = town.ground.resampled(lo, cols, rows, [&](const Eigen::Vector2d& q) { return previous = bend.to_grid(q, previous); });
  town.min = lo;
  town.max = lo + cell * Eigen::Vector2d(cols, rows);
}

}  // namespace steadymap::sim::detail
