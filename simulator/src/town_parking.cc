// A parking lot: rows of bays off aisles, parallel to the street on the route (or the longest
// street), a low fence with an entrance towards that street, lamps and corner trees.
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {
namespace {

constexpr double kBayWidth = 2.5, kBayLength = 5.0, kAisle = 6.5;

int front_edge(const TownBuilder& b, const Block& blk) {
  int best = -1;
  double best_score = -1.0;
  for (int e = 0; e < 4; ++e) {
    const Frontage f = b.frontage(blk, e);
    if (f.street < 0) continue;
    const double score = f.length + (b.streets[f.street].on_route ? 1000.0 : 0.0);
    if (score > best_score) {
      best_score = score;
      best = e;
    }
  }
  return best < 0 ? 2 : best;
}

void bay_row(TownBuilder& b, const Frontage& f, double depth_centre) {
  const double yaw = std::atan2(f.inward.y(), f.inward.x());
  const int n = static_cast<int>((f.length - 6.0) / kBayWidth);
  const double u0 = 0.5 * (f.length - n * kBayWidth) + 0.5 * kBayWidth;
  // Planted islands (kerbed, shrubs 0.8–1.2 m, often a tree) end the rows and break them every
  // 6–10 bays, as car parks are laid out.
  int next_island = b.rng.index(3) + 6;
  for (int k = 0; k < n; ++k) {
    if (k == 0 || k == n - 1 || k == next_island) {
      const double u = u0 + k * kBayWidth;
      b.frontage_box(f, u - 0.5 * kBayWidth + 0.1, u + 0.5 * kBayWidth - 0.1, depth_centre - 0.5 * kBayLength + 0.3,
                     depth_centre + 0.5 * kBayLength - 0.3, b.rng.uniform(0.8, 1.2), b.surface(kitti::kVegetation));
      if (b.rng.bernoulli(0.5)) b.tree(f.start + u * f.along + depth_centre * f.inward);
      if (k == next_island) next_island += 6 + b.rng.index(5);
      continue;
    }
    ParkingBay p;
    p.centre = f.start + (u0 + k * kBayWidth) * f.along + depth_centre * f.inward;
    p.yaw = yaw;
    p.length = kBayLength;
    p.width = kBayWidth;
    b.town.bays.push_back(p);
  }
}

// The lot's boundary: a low fence behind a planted strip along a street (a hedge 1.0–1.5 m tall and
// trees every 10–15 m, the landscaping a car park keeps towards its street), a taller fence
// elsewhere; an entrance 8 m wide in the middle of the front.
void lot_fence(TownBuilder& b, const Frontage& f, bool entrance) {
  const Eigen::Vector2d a = f.start + 0.2 * f.inward, z = f.start + f.length * f.along + 0.2 * f.inward;
  if (f.street >= 0) {
    const double h = b.rng.uniform(1.0, 1.5), mid = 0.5 * f.length, gate = entrance ? 8.0 : 0.0;
    const Surface hedge = b.surface(kitti::kVegetation);
    b.frontage_box(f, 0.0, mid - 0.5 * gate, 0.3, 1.2, h, hedge);
    b.frontage_box(f, mid + 0.5 * gate, f.length, 0.3, 1.2, h, hedge);
    for (double u = b.rng.uniform(3.0, 8.0); u < f.length - 3.0; u += b.rng.uniform(10.0, 15.0)) {
      if (std::abs(u - mid) > 0.5 * gate + 2.0) b.tree(f.start + u * f.along + 0.75 * f.inward);
    }
  }
  if (!entrance) {
    b.fence(a, z, f.street >= 0 ? 1.1 : 1.8);
    return;
  }
  const double gate = 8.0, mid = 0.5 * f.length;
  b.fence(a, a + (mid - 0.5 * gate) * f.along, 1.1);
  b.fence(a + (mid + 0.5 * gate) * f.along, z, 1.1);
}

}  // namespace

void build_parking_lot(TownBuilder& b, const Block& blk) {
  const int front = front_edge(b, blk);
  const Frontage f = b.frontage(blk, front);
  // Rows from the street inwards: single row, aisle, back-to-back rows, aisle, … .
  double d = 2.0;  // behind the planted strip
  bool single = true;
  std::vector<double> aisles;
  while (d + kBayLength <= f.depth - 1.5) {
    bay_row(b, f, d + 0.5 * kBayLength);
    d += kBayLength;
    if (!single && d + kBayLength <= f.depth - 1.5) {
      bay_row(b, f, d + 0.5 * kBayLength);
      d += kBayLength;
    }
    single = false;
    if (d + kAisle + kBayLength > f.depth - 1.5) break;
    aisles.push_back(d + 0.5 * kAisle);
    d += kAisle;
  }
  for (int e = 0; e < 4; ++e) {
    const Frontage side = b.frontage(blk, e);
    lot_fence(b, side, e == front || (side.street >= 0 && b.streets[side.street].on_route));
  }
  for (double a : aisles) {
    for (double u = 12.0; u < f.length - 6.0; u += 25.0) {
      b.pole(f.start + u * f.along + a * f.inward, 0.1, 8.0, b.surface(kitti::kPole));
    }
  }
  b.tree(f.start + 1.0 * f.along + 0.8 * f.inward);
  b.tree(f.start + (f.length - 1.0) * f.along + 0.8 * f.inward);
}

}  // namespace steadymap::sim::detail
