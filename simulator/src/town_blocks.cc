// The land behind the sidewalks: rows of buildings with gaps, fences and hedges; parks; open
// fields (the sparse stretches).
#include <algorithm>
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {
namespace {

void building(TownBuilder& b, const Frontage& f, double u, double width, double setback, double depth) {
  const Eigen::Vector2d c = f.start + (u + 0.5 * width) * f.along + (setback + 0.5 * depth) * f.inward;
  const double yaw = std::atan2(f.along.y(), f.along.x());
  Surface s = b.surface(kitti::kBuilding, b.rng.bernoulli(0.75) ? kWindows : 0);
  s.reflectivity = static_cast<std::uint8_t>(b.rng.uniform(30.0, 62.0));
  const double tall = b.rng.bernoulli(0.15) ? 1.4 : 1.0;
  const double height = std::min(b.cfg.building_height_max * 1.4,
                                 tall * b.rng.uniform(b.cfg.building_height_min, b.cfg.building_height_max));
  b.box(c, yaw, width, depth, height, s);
}

void hedge(TownBuilder& b, const Frontage& f, double u, double width, double offset) {
  const Eigen::Vector2d c = f.start + (u + 0.5 * width) * f.along + offset * f.inward;
  b.box(c, std::atan2(f.along.y(), f.along.x()), width, 0.8, b.rng.uniform(0.9, 1.5), b.surface(kitti::kVegetation));
}

// Buildings side by side along the frontage: mostly terraced, some gaps closed by fences.
void building_row(TownBuilder& b, const Frontage& f) {
  const double max_depth = std::max(6.0, std::min(18.0, 0.5 * f.depth - 1.0));
  double u = b.rng.uniform(0.0, 3.0);
  while (u < f.length - 5.0) {
    const double width = std::min(b.rng.uniform(7.0, 24.0), f.length - u);
    const double setback = b.rng.bernoulli(0.6) ? b.rng.uniform(0.2, 1.0) : b.rng.uniform(1.5, 4.0);
    building(b, f, u, width, setback, b.rng.uniform(std::min(8.0, max_depth), max_depth));
    if (setback > 2.0 && b.rng.bernoulli(0.4)) hedge(b, f, u, width, 0.5 * setback);
    u += width;
    const double r = b.rng.uniform();
    const double gap = r < 0.62 ? b.rng.uniform(0.0, 0.8) : (r < 0.88 ? b.rng.uniform(2.0, 5.0) : b.rng.uniform(6.0, 14.0));
    if (gap > 1.5 && b.rng.bernoulli(0.6)) {
      b.fence(f.start + u * f.along + 0.3 * f.inward, f.start + (u + gap) * f.along + 0.3 * f.inward,
              b.rng.uniform(1.2, 2.0));
    }
    u += gap;
  }
}

void scatter_trees(TownBuilder& b, const Block& blk, double area_per_tree, double edge_clearance) {
  const Eigen::Vector2d lo = blk.inner_lo + Eigen::Vector2d::Constant(edge_clearance);
  const Eigen::Vector2d hi = blk.inner_hi - Eigen::Vector2d::Constant(edge_clearance);
  if (hi.x() <= lo.x() || hi.y() <= lo.y()) return;
  const int n = static_cast<int>((hi - lo).prod() / area_per_tree);
  std::vector<Eigen::Vector2d> placed;
  for (int k = 0, tries = 0; k < n && tries < 20 * n; ++tries) {
    const double px = b.rng.uniform(lo.x(), hi.x());
    const Eigen::Vector2d p(px, b.rng.uniform(lo.y(), hi.y()));
    const bool crowded = std::any_of(placed.begin(), placed.end(), [&](const Eigen::Vector2d& q) { return (p - q).norm() < 6.0; });
    if (crowded) continue;
    placed.push_back(p);
    b.tree(p);
    ++k;
  }
}

void park(TownBuilder& b, const Block& blk) {
  scatter_trees(b, blk, 160.0, 2.0);
  for (int e = 0; e < 4; ++e) {
    const Frontage f = b.frontage(blk, e);
    if (f.street >= 0 && b.rng.bernoulli(0.5)) b.fence(f.start + 0.3 * f.inward, f.start + f.length * f.along + 0.3 * f.inward, 1.1);
  }
}

// Open land: a long fence parallel to each street, set back, and a few distant trees. Along such
// a street nothing marks the position along the direction of travel but the parked cars.
void field(TownBuilder& b, const Block& blk) {
  for (int e = 0; e < 4; ++e) {
    const Frontage f = b.frontage(blk, e);
    if (f.street < 0) continue;
    const double back = b.rng.uniform(3.0, 6.0);
    b.fence(f.start + back * f.inward, f.start + f.length * f.along + back * f.inward, b.rng.uniform(1.3, 1.8));
  }
  scatter_trees(b, blk, 2500.0, 15.0);
}

}  // namespace

void build_blocks(TownBuilder& b) {
  for (const Block& blk : b.blocks) {
    switch (blk.use) {
      case BlockUse::kParkingLot: build_parking_lot(b, blk); break;
      case BlockUse::kPark: park(b, blk); break;
      case BlockUse::kField: field(b, blk); break;
      case BlockUse::kBuildings:
        for (int e = 0; e < 4; ++e) {
          const Frontage f = b.frontage(blk, e);
          if (f.street >= 0 && f.length > 6.0) building_row(b, f);
        }
        break;
    }
  }
}

}  // namespace steadymap::sim::detail
