#include "steadymap/simulator/day.h"

#include <algorithm>
#include <cmath>

#include "steadymap/simulator/rng.h"

namespace steadymap::sim {
namespace {

ParkedVehicle place(const Town& town, std::size_t k, const ParkingConfig& c, Rng& rng) {
  const ParkingBay& bay = town.bays[k];
  ParkedVehicle p;
  p.bay = k;
  p.shape = draw_vehicle(rng, bay.kerbside ? c.kerbside_mix : c.lot_mix);
  if (!bay.kerbside && p.shape.length > bay.length + 0.9) p.shape.length = bay.length + 0.9;
  const Eigen::Vector2d along(std::cos(bay.yaw), std::sin(bay.yaw)), across(-along.y(), along.x());
  double slack = std::max(0.0, 0.5 * (bay.length - p.shape.length));
  double shift = std::clamp(rng.normal(0.0, c.jitter_along), -slack - 0.3, slack + 0.3);
  if (!bay.kerbside) shift = std::clamp(rng.normal(0.0, c.jitter_along), -0.4, 0.4) - 0.2;  // nosed in
  p.centre = bay.centre + shift * along + std::clamp(rng.normal(0.0, c.jitter_across), -0.25, 0.25) * across;
  const bool flip = !bay.kerbside && rng.bernoulli(0.3);  // some reverse into lot bays
  p.yaw = bay.yaw + (flip ? M_PI : 0.0) + rng.normal(0.0, c.jitter_yaw);
  return p;
}

}  // namespace

std::vector<ParkedVehicle> draw_parked_vehicles(const Town& town, const ParkingConfig& c, int day, int index_in_day,
                                                std::uint64_t seed) {
  Rng day_rng(stream_seed(seed, kDayStream, static_cast<std::uint64_t>(day)));
  const double occupancy = day_rng.uniform(c.occupancy_min, c.occupancy_max);
  std::vector<ParkedVehicle> out;
  for (std::size_t k = 0; k < town.bays.size(); ++k) {
    const ParkingBay& bay = town.bays[k];
    ParkedVehicle p;
    if (bay.long_stay) {  // same vehicle and pose every day; present on most days
      Rng rng(stream_seed(seed, kDayStream, 1000000 + k));
      p = place(town, k, c, rng);
      p.long_stay = true;
      if (!(hash_uniform(seed, static_cast<std::uint64_t>(day) * 7919 + 13, k) < c.long_stay_presence)) continue;
    } else {
      std::uint64_t stream = stream_seed(seed, kDayStream, static_cast<std::uint64_t>(day), 1 + k);
      for (int i = 1; i <= index_in_day; ++i) {  // later the same day: some bays have changed
        if (hash_uniform(seed, static_cast<std::uint64_t>(day) * 131 + static_cast<std::uint64_t>(i), k) < c.same_day_turnover) {
          stream = stream_seed(seed, kDayStream, static_cast<std::uint64_t>(day) * 64 + static_cast<std::uint64_t>(i), 1 + k);
        }
      }
      Rng rng(stream);
      if (!rng.bernoulli(occupancy)) continue;
      p = place(town, k, c, rng);
    }
    p.object = kParkedObjectBase + static_cast<std::uint32_t>(k);
    out.push_back(p);
  }
  return out;
}

std::vector<Primitive> parked_primitives(const Town& town, const std::vector<ParkedVehicle>& parked) {
  std::vector<Primitive> out;
  for (const ParkedVehicle& p : parked) {
    vehicle_primitives(p.shape, p.centre, p.yaw, town.ground.base_z(p.centre.x(), p.centre.y()),
                       DynamicClass::kSemiStatic, p.object, &out);
  }
  return out;
}

Eigen::Vector2d Pedestrian::position(double t) const {
  const double len = way.length();
  double x = std::fmod(phase + speed * t, 2.0 * len);
  if (x < 0) x += 2.0 * len;
  if (x > len) x = 2.0 * len - x;
  return way.at(x, lateral);
}

std::vector<Pedestrian> draw_pedestrians(const Town& town, const TrafficConfig& c, std::uint64_t stream) {
  Rng rng(stream);
  double total = 0.0;
  for (const Walkway& w : town.walkways) total += w.length();
  const int n = static_cast<int>(total * c.pedestrians_per_100m / 100.0);
  std::vector<Pedestrian> out;
  for (int k = 0; k < n && !town.walkways.empty(); ++k) {
    Pedestrian p;
    p.way = town.walkways[static_cast<std::size_t>(rng.index(static_cast<int>(town.walkways.size())))];
    p.speed = rng.bernoulli(c.standing_share) ? 0.0 : rng.uniform(1.0, 1.6);
    p.phase = rng.uniform(0.0, 2.0 * p.way.length());
    p.lateral = rng.uniform(-0.7, 0.7);
    p.height = rng.uniform(1.55, 1.9);
    p.object = kPedestrianObjectBase + static_cast<std::uint32_t>(k);
    out.push_back(p);
  }
  return out;
}

}  // namespace steadymap::sim
