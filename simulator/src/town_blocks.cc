// The land behind the sidewalks: rows of buildings with gaps, fences and hedges; parks; open
// fields (the sparse stretches).
#include <algorithm>
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {
namespace {

// Buildings side by side along the frontage, in one of three characters a street front has: a
// terrace (one building after another, few gaps), semi-detached pairs (9–14 m wide, 2.5–5 m apart:
// the side walls and the gaps between pairs face along the street) or a mixed front of shops,
// flats and houses with gaps of every size. Gaps are closed by fences or gates on some plots.
void building_row(TownBuilder& b, const Frontage& f) {
  const double max_depth = std::max(6.0, std::min(18.0, 0.5 * f.depth - 1.0));
  const double r_character = b.rng.uniform();
  const int character = r_character < 0.35 ? 0 : (r_character < 0.7 ? 1 : 2);  // terrace, semis, mixed
  const double street_setback = b.rng.uniform(1.5, 5.0);  // houses of one street keep one building line
  double u = b.rng.uniform(0.0, 3.0);
  while (u < f.length - 5.0) {
    double width = 0.0, setback = 0.0, gap = 0.0;
    const double r = b.rng.uniform();
    switch (character) {
      case 0:
        width = b.rng.uniform(15.0, 40.0);
        setback = street_setback + b.rng.uniform(-0.3, 0.3);
        gap = r < 0.7 ? 0.0 : b.rng.uniform(1.0, 4.0);
        break;
      case 1:
        width = b.rng.uniform(9.0, 14.0);
        setback = street_setback + b.rng.uniform(-0.8, 0.8);
        gap = b.rng.uniform(2.5, 5.0);
        break;
      default:
        width = b.rng.uniform(7.0, 24.0);
        setback = b.rng.bernoulli(0.4) ? b.rng.uniform(0.2, 1.0) : b.rng.uniform(1.5, 5.0);
        gap = r < 0.62 ? b.rng.uniform(0.0, 0.8) : (r < 0.88 ? b.rng.uniform(2.0, 5.0) : b.rng.uniform(6.0, 14.0));
        break;
    }
    width = std::min(width, f.length - u);
    building(b, f, u, width, std::max(0.2, setback), b.rng.uniform(std::min(8.0, max_depth), max_depth),
             character == 2 ? BuildingKind::kAny : BuildingKind::kHouses);
    u += width;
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

// A park: trees on grass behind railings or a low wall with railings, entrances with piers every
// 40–90 m, benches and bins along the edge path, shrubberies, and a shelter or kiosk.
void park(TownBuilder& b, const Block& blk) {
  scatter_trees(b, blk, 160.0, 2.0);
  for (int e = 0; e < 4; ++e) {
    const Frontage f = b.frontage(blk, e);
    if (f.street < 0) continue;
    const bool wall = b.rng.bernoulli(0.5);
    const Surface pier = b.surface(kitti::kOtherStructure);
    for (double u = 0.0; u < f.length;) {
      const double run = std::min(f.length - u, b.rng.uniform(40.0, 90.0));
      if (wall) b.frontage_box(f, u, u + run, 0.1, 0.45, 0.6, pier);
      b.fence(f.start + u * f.along + 0.3 * f.inward, f.start + (u + run) * f.along + 0.3 * f.inward, wall ? 1.5 : 1.1);
      b.frontage_box(f, u + run - 0.35, u + run + 0.35, 0.0, 0.7, 1.8, pier);  // entrance piers
      b.frontage_box(f, u + run + 2.6, u + run + 3.3, 0.0, 0.7, 1.8, pier);
      u += run + 3.0;
    }
    for (double u = b.rng.uniform(5.0, 20.0); u < f.length - 5.0; u += b.rng.uniform(15.0, 35.0)) {
      const Surface s = b.surface(kitti::kOtherObject);
      if (b.rng.bernoulli(0.6)) b.frontage_box(f, u, u + 1.8, 2.0, 2.6, 0.85, s);  // bench
      else b.frontage_box(f, u, u + 0.55, 2.0, 2.55, 1.0, s);                     // bin
    }
    for (int k = 0, n = b.rng.index(3); k < n; ++k) {  // shrubbery
      const double u = b.rng.uniform(3.0, std::max(3.5, f.length - 8.0));
      b.frontage_box(f, u, u + b.rng.uniform(3.0, 8.0), 1.0, b.rng.uniform(2.0, 4.0), b.rng.uniform(1.0, 2.0),
                     b.surface(kitti::kVegetation));
    }
    if (b.rng.bernoulli(0.4) && f.length > 30.0) {  // a shelter, kiosk or toilet block
      const double u = b.rng.uniform(5.0, f.length - 12.0);
      b.frontage_box(f, u, u + b.rng.uniform(3.0, 7.0), 4.0, 4.0 + b.rng.uniform(2.5, 4.0), b.rng.uniform(2.5, 3.5),
                     b.surface(kitti::kBuilding));
    }
  }
}

// The roadside boundary of open land along a frontage from u0 to u1 at w (m into the block): a
// hedge trimmed for the road's sight lines (1.0–2.0 m thick, 1.0–1.7 m tall) or a post-and-rail
// fence, broken by field gates 3.5–5 m wide every 50–140 m. The ends of a hedge at a gate face
// along the road.
void field_boundary(TownBuilder& b, const Frontage& f, double u0, double u1, double w, bool hedge) {
  const double thick = b.rng.uniform(1.0, 2.0), height = b.rng.uniform(1.0, 1.7);
  const Surface green = b.surface(kitti::kVegetation);
  double u = u0;
  while (u < u1) {
    const double run = std::min(u1 - u, b.rng.uniform(50.0, 140.0));
    if (hedge) {
      b.frontage_box(f, u, u + run, w, w + thick, height, green);
      if (b.rng.bernoulli(0.3)) b.tree(f.start + (u + b.rng.uniform(0.0, run)) * f.along + (w + 0.5 * thick) * f.inward);
    } else {
      b.fence(f.start + u * f.along + w * f.inward, f.start + (u + run) * f.along + w * f.inward, b.rng.uniform(1.1, 1.5));
    }
    u += run + b.rng.uniform(3.5, 5.0);
  }
}

// Allotments behind the roadside boundary: plots 8–12 m wide, most with a shed (1.8–2.5 m by
// 1.5–2.5 m, 2.0–2.4 m tall) and compost bins near the path along the road.
void allotments(TownBuilder& b, const Frontage& f, double back) {
  for (double u = b.rng.uniform(1.0, 4.0); u < f.length - 8.0; u += b.rng.uniform(8.0, 12.0)) {
    const double w = back + b.rng.uniform(2.5, 6.0);
    if (b.rng.bernoulli(0.65)) {
      const double len = b.rng.uniform(1.8, 2.5);
      b.frontage_box(f, u, u + len, w, w + b.rng.uniform(1.5, 2.5), b.rng.uniform(2.0, 2.4),
                     b.surface(kitti::kOtherStructure));
    }
    if (b.rng.bernoulli(0.4)) {
      const double cu = u + b.rng.uniform(3.0, 6.0);
      b.frontage_box(f, cu, cu + 1.0, w, w + 1.0, 1.0, b.surface(kitti::kOtherObject));
    }
  }
}

// Open land: fields or allotments behind a roadside hedge or fence. Fields are divided by
// hedgerows left to grow (1.5–3 m thick, 2.0–3.5 m tall, standing above the trimmed roadside
// hedge) and fences that meet the road every 30–90 m (paddocks and small fields at a town's
// edge); the odd barn or shed is set back; a few trees. The sparse stretches: far less to see than
// in the streets, but what the edge of a town has.
void field(TownBuilder& b, const Block& blk) {
  for (int e = 0; e < 4; ++e) {
    const Frontage f = b.frontage(blk, e);
    if (f.street < 0) continue;
    const double back = b.rng.uniform(1.0, 5.0);
    field_boundary(b, f, 0.0, f.length, back, b.rng.bernoulli(0.6));
    if (f.depth > 25.0 && b.rng.bernoulli(0.4)) {
      allotments(b, f, back + 1.0);
      continue;
    }
    const double reach = std::min(0.5 * f.depth, 60.0);
    for (double u = b.rng.uniform(10.0, 50.0); u < f.length - 10.0; u += b.rng.uniform(30.0, 90.0)) {
      const Eigen::Vector2d from = f.start + u * f.along + (back + 1.0) * f.inward;
      if (b.rng.bernoulli(0.6)) {
        const double thick = b.rng.uniform(1.5, 3.0);
        b.frontage_box(f, u - 0.5 * thick, u + 0.5 * thick, back + 1.0, back + reach, b.rng.uniform(2.0, 3.5),
                       b.surface(kitti::kVegetation));
      } else {
        b.fence(from, from + reach * f.inward, b.rng.uniform(1.1, 1.5));
      }
    }
    if (b.rng.bernoulli(0.35) && f.length > 40.0) {  // a barn or a shed
      const double w = b.rng.uniform(8.0, 20.0), u = b.rng.uniform(5.0, f.length - w - 5.0);
      const double set = back + b.rng.uniform(8.0, 25.0);
      b.frontage_box(f, u, u + w, set, set + b.rng.uniform(6.0, 12.0), b.rng.uniform(4.0, 7.0),
                     b.surface(kitti::kBuilding));
    }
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
