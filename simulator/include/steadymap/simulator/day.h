#pragma once
// What changes between days: which bays hold a parked vehicle, which vehicle and exactly where;
// and the people on the sidewalks. Long-stay vehicles stand in the same place, the same way, on
// most days; the second traversal of a day re-draws only some short-stay bays.
#include <cstdint>
#include <vector>

#include "steadymap/simulator/town.h"
#include "steadymap/simulator/traffic.h"
#include "steadymap/simulator/vehicles.h"

namespace steadymap::sim {

struct ParkingConfig {
  double occupancy_min = 0.45;          ///< share of short-stay bays occupied, drawn per day in [min, max]
  double occupancy_max = 0.80;
  double long_stay_presence = 0.9;      ///< probability that a long-stay vehicle is there on a day
  double same_day_turnover = 0.2;       ///< share of short-stay bays re-drawn for a later traversal of a day
  double jitter_along = 0.3;            ///< m (1σ) of the vehicle's position along its bay
  double jitter_across = 0.1;           ///< m (1σ) across its bay
  double jitter_yaw = 0.03;             ///< rad (1σ)
  /// Vans, lorries along streets: Great Britain's licensed fleet is ~81 % cars, ~11 % light goods
  /// vehicles, ~1.3 % heavy goods vehicles (DfT vehicle licensing statistics, table VEH0101, 2023);
  /// a lorry parked at the kerb of a street is rarer still.
  VehicleMix kerbside_mix{0.11, 0.01, 0.0};
  VehicleMix lot_mix{0.11, 0.0, 0.0};  ///< vans in lots and driveways
};

struct ParkedVehicle {
  std::size_t bay = 0;
  VehicleShape shape;
  Eigen::Vector2d centre{0.0, 0.0};  ///< m, frame L
  double yaw = 0.0;
  bool long_stay = false;
  std::uint32_t object = 0;          ///< object id of its primitives
};

/// The parked vehicles of traversal `index_in_day` of day `day`.
std::vector<ParkedVehicle> draw_parked_vehicles(const Town& town, const ParkingConfig& config, int day,
                                                int index_in_day, std::uint64_t seed);
/// Their primitives (semi-static, true ids of parked vehicles), frame L.
std::vector<Primitive> parked_primitives(const Town& town, const std::vector<ParkedVehicle>& parked);

/// A person on a walkway: walks to and fro (speed > 0) or stands still.
struct Pedestrian {
  Walkway way;
  double speed = 1.3;       ///< m/s, 0 = standing
  double phase = 0.0;       ///< m along the to-and-fro walk at t = 0
  double lateral = 0.0;     ///< m off the walkway line
  double height = 1.75;     ///< m
  std::uint32_t object = 0;
  /// Position (frame L) and speed at time t (s).
  Eigen::Vector2d position(double t) const;
};

std::vector<Pedestrian> draw_pedestrians(const Town& town, const TrafficConfig& config, std::uint64_t stream);

/// Object ids of things that are not static town primitives.
constexpr std::uint32_t kParkedObjectBase = 1000000;
constexpr std::uint32_t kTrafficObjectBase = 2000000;
constexpr std::uint32_t kPedestrianObjectBase = 3000000;

}  // namespace steadymap::sim
