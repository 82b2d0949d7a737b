// Buildings as a street sees them. A real street front is not one flat wall: houses of a terrace
// stand a little in or out of line, bay windows and porches stand out of the wall, shop fronts are
// set back behind pillars, blocks of flats carry balconies with solid parapets, and front gardens
// are closed by low walls and divided by party walls or fences that run from the house to the
// pavement. These are the surfaces that face along the street, so they are what fixes a lidar's
// position along it; the dimensions are those of ordinary British street fronts (terraced house
// frontages 4.5–7 m, bay windows projecting 0.6–1.0 m, balconies 1.2–1.6 m deep with 1.1 m
// parapets, storeys ~3 m), drawn per building, never per street or per result.
#include <algorithm>
#include <cmath>

#include "town_builder.h"

namespace steadymap::sim::detail {
namespace {

constexpr double kStorey = 3.0;  // m, floor to floor

// Placement along a frontage: u along it, w into the block (from the back of the pavement).
Eigen::Vector2d at(const Frontage& f, double u, double w) { return f.start + u * f.along + w * f.inward; }
double yaw_of(const Frontage& f) { return std::atan2(f.along.y(), f.along.x()); }

Surface facade_surface(TownBuilder& b, bool windows) {
  Surface s = b.surface(kitti::kBuilding, windows ? kWindows : 0);
  s.reflectivity = static_cast<std::uint8_t>(b.rng.uniform(30.0, 62.0));
  return s;
}

// A wall or fence across the front garden, from the house (w = wall_w) to the pavement (w = 0).
void garden_divider(TownBuilder& b, const Frontage& f, double u, double wall_w) {
  if (wall_w < 1.2) return;
  const double r = b.rng.uniform();
  if (r < 0.45) {  // brick wall
    b.frontage_box(f, u - 0.11, u + 0.11, 0.0, wall_w, b.rng.uniform(0.8, 1.8), b.surface(kitti::kOtherStructure));
  } else if (r < 0.8) {  // close-boarded fence
    b.fence(at(f, u, 0.1), at(f, u, wall_w), b.rng.uniform(1.0, 1.8));
  } else {  // privet hedge
    b.frontage_box(f, u - 0.35, u + 0.35, 0.1, wall_w, b.rng.uniform(1.0, 1.7), b.surface(kitti::kVegetation));
  }
}

// The low wall along the pavement with a gap from g0 to g0 + gate (a gate or a driveway), or a
// hedge, or nothing (an open front).
void front_boundary(TownBuilder& b, const Frontage& f, double u0, double u1, double g0, double gate) {
  const double r = b.rng.uniform();
  if (r < 0.3) return;
  if (r < 0.75) {
    const Surface wall = b.surface(kitti::kOtherStructure);
    const double h = b.rng.uniform(0.5, 1.1);
    b.frontage_box(f, u0, g0, 0.05, 0.3, h, wall);
    b.frontage_box(f, g0 + gate, u1, 0.05, 0.3, h, wall);
    for (double pier : {g0, g0 + gate}) b.frontage_box(f, pier - 0.2, pier + 0.2, 0.0, 0.4, h + 0.25, wall);
  } else {
    const Surface hedge = b.surface(kitti::kVegetation);
    const double h = b.rng.uniform(0.9, 1.6);
    b.frontage_box(f, u0, g0, 0.1, 0.8, h, hedge);
    b.frontage_box(f, g0 + gate, u1, 0.1, 0.8, h, hedge);
  }
}

// Bins, a bicycle shed or a bench in a front garden: small objects that stay for years.
void garden_clutter(TownBuilder& b, const Frontage& f, double u0, double u1, double wall_w) {
  if (wall_w < 1.6 || !b.rng.bernoulli(0.45)) return;
  const double u = b.rng.uniform(u0 + 0.6, std::max(u0 + 0.7, u1 - 0.6));
  const double w = b.rng.uniform(0.6, wall_w - 0.6);
  const Surface s = b.surface(kitti::kOtherObject);
  if (b.rng.bernoulli(0.7)) {
    for (int k = 0, n = 1 + b.rng.index(3); k < n; ++k) {  // wheelie bins 0.58 × 0.74 × 1.07 m
      b.frontage_box(f, u + 0.65 * k, u + 0.65 * k + 0.58, w, w + 0.74, 1.07, s);
    }
  } else {
    b.frontage_box(f, u, u + b.rng.uniform(1.0, 2.0), w, w + b.rng.uniform(0.6, 1.0), b.rng.uniform(1.2, 1.8), s);
  }
}

// Houses 4.5–7 m wide under one roof line (a terrace, or a semi-detached pair), each a little in or
// out of line, with bay windows, porches and front gardens.
void terrace(TownBuilder& b, const Frontage& f, double u0, double width, double setback, double depth) {
  const double roof = b.rng.uniform(b.cfg.building_height_min, std::min(b.cfg.building_height_max, 10.0));
  const bool bays = b.rng.bernoulli(0.65), two_storey_bays = b.rng.bernoulli(0.4);
  const bool staggered = b.rng.bernoulli(0.35);  // on a curve or a slope the houses step
  double u = u0;
  double step = 0.0;
  while (u < u0 + width - 2.0) {
    const double w = std::min(b.rng.uniform(4.5, 7.0), u0 + width - u);
    if (staggered) step = std::clamp(step + b.rng.uniform(-0.5, 0.5), -0.9, 0.9);
    const double face = std::max(0.2, setback + step);
    const Surface wall = facade_surface(b, true);
    b.frontage_box(f, u, u + w, face, face + depth, roof + b.rng.uniform(-0.2, 0.2), wall);
    const bool door_left = b.rng.bernoulli(0.5);
    if (bays && w > 4.2 && face > 0.9) {  // a canted or square bay beside the door
      const double bw = b.rng.uniform(2.2, 3.0), proj = std::min(face - 0.3, b.rng.uniform(0.6, 1.0));
      const double bu = door_left ? u + w - 0.4 - bw : u + 0.4;
      b.frontage_box(f, bu, bu + bw, face - proj, face + 0.1, two_storey_bays ? 2 * kStorey - 0.3 : kStorey - 0.2,
                   facade_surface(b, true));
    }
    if (face > 1.3 && b.rng.bernoulli(0.4)) {  // a porch or a step with a canopy over the door
      const double du = door_left ? u + 0.5 : u + w - 1.9;
      b.frontage_box(f, du, du + 1.4, face - 1.0, face + 0.1, b.rng.uniform(2.3, 2.9), facade_surface(b, false));
    }
    if (face > 1.2) {
      garden_divider(b, f, u, face);
      // A front garden deep enough for a car (a 4.8 m car and a step) is often paved as a
      // driveway behind a dropped kerb: no parking on the street in front of it.
      const bool driveway = face > 5.3 && w > 4.4 && b.rng.bernoulli(0.55);
      const double gate = driveway ? b.rng.uniform(2.6, 3.2) : b.rng.uniform(0.9, 1.2);
      const double g0 = door_left ? u + w - 0.3 - gate : u + 0.3;
      if (driveway) {
        ParkingBay bay;
        bay.centre = at(f, g0 + 0.5 * gate, 0.5 * face);
        bay.yaw = std::atan2(f.inward.y(), f.inward.x());
        bay.length = face - 0.5;
        bay.width = gate;
        b.town.bays.push_back(bay);
        b.add_kerb_gap(f, g0 - 0.6, g0 + gate + 0.6);
      } else {
        garden_clutter(b, f, u, u + w, face);
      }
      front_boundary(b, f, u + 0.15, u + w - 0.15, g0, gate);
    }
    u += w;
  }
  garden_divider(b, f, u, std::max(0.2, setback + step));  // the end of the terrace's last garden
}

// Shops: upper floors on the building line, the ground floor's shop fronts set back behind
// pillars, a fascia board over them.
void shops(TownBuilder& b, const Frontage& f, double u0, double width, double setback, double depth) {
  const double height = b.rng.uniform(b.cfg.building_height_min + 2.0, b.cfg.building_height_max);
  const double ground_floor = b.rng.uniform(3.3, 4.2), recess = b.rng.uniform(0.4, 1.3);
  const Surface wall = facade_surface(b, true);
  b.frontage_box(f, u0, u0 + width, setback, setback + depth, height - ground_floor, wall, ground_floor);
  b.frontage_box(f, u0, u0 + width, setback + recess, setback + depth, ground_floor, facade_surface(b, true));
  const Surface pillar = facade_surface(b, false);
  for (double u = u0; u <= u0 + width + 1e-6;) {
    b.frontage_box(f, std::max(u0, u - 0.3), std::min(u0 + width, u + 0.3), setback, setback + recess + 0.1,
                 ground_floor, pillar);
    u += b.rng.uniform(3.5, 6.5);
    if (u > u0 + width - 1.5 && u < u0 + width + 1e-6) u = u0 + width;
  }
  const Surface fascia = b.surface(kitti::kOtherStructure);
  b.frontage_box(f, u0, u0 + width, setback - 0.25, setback, 0.8, fascia, ground_floor - 0.8);
}

// Flats: a block on the building line with balconies (solid parapets) on the upper floors and a
// canopied entrance.
void flats(TownBuilder& b, const Frontage& f, double u0, double width, double setback, double depth) {
  const double height = b.rng.uniform(std::max(b.cfg.building_height_min, 9.0), b.cfg.building_height_max * 1.3);
  b.frontage_box(f, u0, u0 + width, setback, setback + depth, height, facade_surface(b, true));
  const int floors = static_cast<int>(height / kStorey);
  const double bw = b.rng.uniform(2.5, 4.0), pitch = bw + b.rng.uniform(1.5, 3.5);
  const double proj = b.rng.uniform(1.2, 1.6);
  const Surface parapet = b.surface(kitti::kOtherStructure);
  for (int floor = 1; floor < floors; ++floor) {
    const double offset = (floor % 2 == 1) ? 0.0 : b.rng.uniform(0.0, 0.5 * pitch);  // some blocks stagger them
    for (double u = u0 + 1.0 + offset; u + bw < u0 + width - 0.8; u += pitch) {
      b.frontage_box(f, u, u + bw, setback - proj, setback, 1.1, parapet, floor * kStorey - 0.2);
    }
  }
  if (setback > 2.0) front_boundary(b, f, u0 + 0.15, u0 + width - 0.15, u0 + 0.5 * width - 1.0, 2.0);
  if (setback > 1.6) {
    const double eu = u0 + b.rng.uniform(1.0, std::max(1.1, width - 4.0));
    b.frontage_box(f, eu, eu + 3.0, setback - 1.5, setback + 0.1, b.rng.uniform(2.8, 3.4), facade_surface(b, false));
  }
}

}  // namespace

void TownBuilder::frontage_box(const Frontage& f, double u0, double u1, double w0, double w1, double height,
                               const Surface& s, double lift) {
  if (u1 - u0 < 0.05 || w1 - w0 < 0.05) return;
  const Eigen::Vector2d c = at(f, 0.5 * (u0 + u1), 0.5 * (w0 + w1));
  if (lift <= 0.0) {
    box(c, yaw_of(f), u1 - u0, w1 - w0, height, s);
    return;
  }
  const double g = ground_z(c);
  town.primitives.push_back(make_box(c, yaw_of(f), u1 - u0, w1 - w0, g - lift - height, g - lift, g, s));
}

void TownBuilder::add_kerb_gap(const Frontage& f, double u0, double u1) {
  if (f.street < 0) return;
  const Street& s = streets[static_cast<std::size_t>(f.street)];
  const Eigen::Vector2d p0 = at(f, u0, 0.0) - s.a, p1 = at(f, u1, 0.0) - s.a;
  const double a = p0.dot(s.dir()), c = p1.dot(s.dir());
  kerb_gaps.push_back({f.street, p0.dot(s.normal(kLeft)) > 0 ? kLeft : kRight, std::min(a, c), std::max(a, c)});
}

void building(TownBuilder& b, const Frontage& f, double u, double width, double setback, double depth,
              BuildingKind kind) {
  const double r = b.rng.uniform();
  if ((kind == BuildingKind::kHouses || r < 0.55) && setback > 0.3) {
    terrace(b, f, u, width, setback, depth);
  } else if (r < 0.8 && setback < 2.5) {
    shops(b, f, u, width, setback, depth);
  } else {
    flats(b, f, u, width, setback, depth);
  }
}

}  // namespace steadymap::sim::detail
