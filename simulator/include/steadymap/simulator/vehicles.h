#pragma once
// Vehicles and people as primitives: a car is a lower body, a cabin and a skirt between the
// wheels; vans and trucks are taller boxes; buses one long box; a person a cylinder.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "steadymap/simulator/primitives.h"
#include "steadymap/simulator/rng.h"

namespace steadymap::sim {

enum class VehicleType : std::uint8_t { kCar, kVan, kTruck, kBus };

struct VehicleShape {
  VehicleType type = VehicleType::kCar;
  double length = 4.4;             ///< m
  double width = 1.8;              ///< m
  double height = 1.5;             ///< m
  std::uint8_t reflectivity = 40;  ///< paint (intensity scale)
  // Car side profile (the convex hull of a real car's): bonnet length in front of the screen, the
  // run of the tail from the roof's end to the rear face, and the height where the rear face starts.
  double bonnet = 1.0;       ///< m
  double tail = 0.4;         ///< m (hatchback / estate 0.25–0.55, saloon boot 1.0–1.3)
  double tail_height = 0.9;  ///< m above the ground
  /// True SemanticKITTI id when parked (car 10, truck 18, bus 13); vans are cars.
  std::uint16_t semantic() const;
};

/// Probabilities of each type when drawing a vehicle.
struct VehicleMix {
  double van = 0.15;    ///< share of vans
  double truck = 0.04;  ///< share of trucks
  double bus = 0.0;     ///< share of buses
};

/// A random vehicle of the mix, with sizes spread like real ones.
VehicleShape draw_vehicle(Rng& rng, const VehicleMix& mix);

/// The primitives of a vehicle standing at `centre` (frame L) with `yaw`, on ground z `ground_z`
/// (z down), with the given true class and object id; appended to `out`.
void vehicle_primitives(const VehicleShape& shape, const Eigen::Vector2d& centre, double yaw, double ground_z,
                        DynamicClass dynamic, std::uint32_t object, std::vector<Primitive>* out);

/// A standing or walking person (cylinder) of that height at `centre` on ground z `ground_z`.
Primitive person_primitive(const Eigen::Vector2d& centre, double height, double ground_z, DynamicClass dynamic,
                           std::uint32_t object);

}  // namespace steadymap::sim
