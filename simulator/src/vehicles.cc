#include "steadymap/simulator/vehicles.h"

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
  } else {
    v = {VehicleType::kCar, rng.uniform(3.9, 4.9), rng.uniform(1.7, 1.9), rng.uniform(1.4, 1.6), 0};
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
    case VehicleType::kCar: {
      const double belt = 0.62 * v.height;
      out->push_back(make_box(centre, yaw, v.length, v.width, g - belt, g - 0.30, g, s));
      out->push_back(make_box(centre - 0.05 * v.length * fwd, yaw, 0.55 * v.length, v.width - 0.12, g - v.height,
                              g - belt, g, s));
      out->push_back(make_box(centre, yaw, v.length - 1.6, v.width - 0.3, g - 0.30, g - 0.12, g, s));
      break;
    }
    case VehicleType::kVan: {
      out->push_back(make_box(centre - 0.08 * v.length * fwd, yaw, 0.84 * v.length, v.width, g - v.height, g - 0.35,
                              g, s));
      out->push_back(make_box(centre + 0.42 * v.length * fwd, yaw, 0.16 * v.length, v.width, g - 1.05, g - 0.35, g, s));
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
