#include "steadymap/simulator/vehicles.h"

#include <algorithm>

#include "steadymap/simulator/semantic.h"

namespace steadymap::sim {

std::uint16_t VehicleShape::semantic() const {
  switch (type) {
    case VehicleType::kTruck: return kitti::kTruck;
    case VehicleType::kBus: return kitti::kBus;
    default: return kitti::kCar;
  }
}

VehicleShape draw_vehicle(Rng& rng, const VehicleMix& mix) {
  VehicleShape v;
  const double u = rng.uniform();
  if (u < mix.bus) {
    v = {VehicleType::kBus, rng.uniform(10.5, 12.0), 2.55, rng.uniform(3.0, 4.2), 0};
  } else if (u < mix.bus + mix.truck) {
    v = {VehicleType::kTruck, rng.uniform(6.5, 8.5), rng.uniform(2.3, 2.5), rng.uniform(2.9, 3.5), 0};
  } else if (u < mix.bus + mix.truck + mix.van) {
    v = {VehicleType::kVan, rng.uniform(4.8, 5.9), rng.uniform(1.9, 2.1), rng.uniform(1.9, 2.5), 0};
  } else {  // city car, hatchback, saloon, estate, SUV
    const double r = rng.uniform();
    if (r < 0.15) v = {VehicleType::kCar, rng.uniform(3.5, 3.9), rng.uniform(1.6, 1.7), rng.uniform(1.45, 1.55), 0};
    else if (r < 0.5) v = {VehicleType::kCar, rng.uniform(3.9, 4.4), rng.uniform(1.7, 1.8), rng.uniform(1.42, 1.5), 0};
    else if (r < 0.7) v = {VehicleType::kCar, rng.uniform(4.5, 4.95), rng.uniform(1.75, 1.85), rng.uniform(1.40, 1.48), 0};
    else if (r < 0.85) v = {VehicleType::kCar, rng.uniform(4.5, 4.9), rng.uniform(1.75, 1.85), rng.uniform(1.45, 1.52), 0};
    else v = {VehicleType::kCar, rng.uniform(4.3, 4.8), rng.uniform(1.8, 1.95), rng.uniform(1.6, 1.75), 0};
    const bool saloon = r >= 0.5 && r < 0.7;
    v.bonnet = rng.uniform(0.9, 1.2);
    v.tail = saloon ? rng.uniform(1.0, 1.3) : rng.uniform(0.25, 0.55);  // boot lid, or a hatch / estate tailgate
    v.tail_height = saloon ? rng.uniform(0.95, 1.05) : rng.uniform(0.85, 1.0);
  }
  v.reflectivity = static_cast<std::uint8_t>(rng.uniform(18.0, 80.0));
  return v;
}

void vehicle_primitives(const VehicleShape& v, const Eigen::Vector2d& centre, double yaw, double ground_z,
                        DynamicClass dynamic, std::uint32_t object, std::vector<Primitive>* out) {
  Surface s;
  s.semantic = v.semantic();
  s.dynamic = dynamic;
  s.reflectivity = v.reflectivity;
  s.flags = kVehicle;
  s.object = object;
  const Eigen::Vector2d fwd(std::cos(yaw), std::sin(yaw));
  const double g = ground_z;  // z down: heights above the ground are g − h
  switch (v.type) {
    case VehicleType::kCar: {  // the convex hull of the side profile: bumper, bonnet + raked screen, roof, tail
      const double L = 0.5 * v.length, H = v.height;
      out->push_back(make_profiled_box(centre, yaw, v.width,
                                       {{-L, 0.30}, {L, 0.30}, {L, 0.65}, {L - 0.2, 0.8}, {L - v.bonnet - 0.65, H},
                                        {-L + v.tail, H}, {-L, v.tail_height}},
                                       g, s));
      out->back().glass_above = static_cast<float>(std::min(v.tail_height, 1.0));  // windows above the belt line
      out->push_back(make_box(centre, yaw, v.length - 1.6, v.width - 0.3, g - 0.30, g - 0.12, g, s));  // wheels
      break;
    }
    case VehicleType::kVan: {  // short bonnet, steep screen, boxy load space, flat rear doors
      const double L = 0.5 * v.length, H = v.height;
      out->push_back(make_profiled_box(centre, yaw, v.width,
                                       {{-L, 0.35}, {L, 0.35}, {L, 0.90}, {L - 1.1, H}, {-L, H}}, g,
                                       s));
      out->push_back(make_box(centre, yaw, v.length - 1.8, v.width - 0.3, g - 0.35, g - 0.15, g, s));
      break;
    }
    case VehicleType::kTruck: {
      const double cab = 2.2;
      out->push_back(make_box(centre + (0.5 * v.length - 0.5 * cab) * fwd, yaw, cab, v.width - 0.1, g - (v.height - 0.4),
                              g - 0.45, g, s));
      out->push_back(make_box(centre - 0.5 * cab * fwd, yaw, v.length - cab - 0.2, v.width, g - v.height, g - 0.9, g, s));
      out->push_back(make_box(centre, yaw, v.length - 1.0, v.width - 0.5, g - 0.9, g - 0.25, g, s));
      break;
    }
    case VehicleType::kBus:
      out->push_back(make_box(centre, yaw, v.length, v.width, g - v.height, g - 0.35, g, s));
      break;
  }
}

Primitive person_primitive(const Eigen::Vector2d& centre, double height, double ground_z, DynamicClass dynamic,
                           std::uint32_t object) {
  Surface s;
  s.semantic = kitti::kPerson;
  s.dynamic = dynamic;
  s.reflectivity = kitti::reflectivity(kitti::kPerson);
  s.object = object;
  return make_cylinder(centre, 0.24, ground_z - height, ground_z, ground_z, s);
}

}  // namespace steadymap::sim
