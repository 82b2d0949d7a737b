#include "steadymap/simulator/labels.h"

#include "steadymap/simulator/semantic.h"

namespace steadymap::sim {
namespace {

bool is_vehicle(std::uint16_t id) { return (id >= 10 && id <= 20) || (id >= 252 && id != 254); }
bool is_person(std::uint16_t id) { return id == kitti::kPerson || id == kitti::kMovingPerson; }
bool is_ground(std::uint16_t id) {
  return id == kitti::kRoad || id == kitti::kParking || id == kitti::kSidewalk || id == kitti::kTerrain ||
         id == kitti::kLaneMarking;
}

std::uint16_t static_id(std::uint16_t moving) {
  switch (moving) {
    case kitti::kMovingCar: return kitti::kCar;
    case kitti::kMovingPerson: return kitti::kPerson;
    case kitti::kMovingBus: return kitti::kBus;
    case kitti::kMovingTruck: return kitti::kTruck;
    default: return kitti::kOtherVehicle;
  }
}

std::uint16_t other_ground(std::uint16_t id, Rng& rng) {
  switch (id) {
    case kitti::kRoad: return rng.bernoulli(0.5) ? kitti::kSidewalk : kitti::kParking;
    case kitti::kSidewalk: return rng.bernoulli(0.7) ? kitti::kRoad : kitti::kTerrain;
    case kitti::kParking: return kitti::kRoad;
    case kitti::kLaneMarking: return kitti::kRoad;
    default: return kitti::kVegetation;  // terrain
  }
}

std::uint16_t label_of(const SimReturn& r, const LabelNoiseConfig& c, std::uint64_t stream, Rng& rng) {
  std::uint16_t id = r.semantic;
  if (id >= 252) id = rng.bernoulli(c.moving_static_id) ? static_id(id) : id;
  if (is_vehicle(id)) {
    if (hash_uniform(stream, r.object, 5) < c.object_miss) return kitti::kBuilding;
    const double p = r.vehicle_edge ? c.edge_confusion : c.vehicle_confusion;
    if (rng.bernoulli(p)) return rng.bernoulli(0.6) ? kitti::kBuilding : kitti::kVegetation;
    return id;
  }
  if (is_person(id)) return rng.bernoulli(c.person_confusion) ? (rng.bernoulli(0.5) ? kitti::kPole : kitti::kVegetation) : id;
  if (is_ground(id)) return rng.bernoulli(c.ground_confusion) ? other_ground(id, rng) : id;
  return rng.bernoulli(c.static_as_car) ? kitti::kCar : id;
}

}  // namespace

std::vector<std::size_t> bin_order(const SimScan& scan) {
  std::vector<std::size_t> order;
  order.reserve(scan.returns.size() / 2);
  for (std::size_t i = 0; i < scan.returns.size(); ++i) {  // laser-major storage is ring-major order
    if (scan.returns[i].range_raw != 0) order.push_back(i);
  }
  return order;
}

std::vector<std::uint32_t> network_labels(const SimScan& scan, const std::vector<std::size_t>& order,
                                          const LabelNoiseConfig& config, std::uint64_t stream) {
  Rng rng(stream);
  std::vector<std::uint32_t> labels(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) labels[i] = label_of(scan.returns[order[i]], config, stream, rng);
  return labels;
}

}  // namespace steadymap::sim
