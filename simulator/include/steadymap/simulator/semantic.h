#pragma once
// SemanticKITTI ids used by the simulated world (CONVENTIONS §2) and the reflectivity of each
// material, which drives the simulated intensity.
#include <cstdint>

namespace steadymap::sim::kitti {

constexpr std::uint16_t kUnlabeled = 0;
constexpr std::uint16_t kCar = 10;
constexpr std::uint16_t kBus = 13;
constexpr std::uint16_t kTruck = 18;
constexpr std::uint16_t kOtherVehicle = 20;
constexpr std::uint16_t kPerson = 30;
constexpr std::uint16_t kRoad = 40;
constexpr std::uint16_t kParking = 44;
constexpr std::uint16_t kSidewalk = 48;
constexpr std::uint16_t kBuilding = 50;
constexpr std::uint16_t kFence = 51;
constexpr std::uint16_t kOtherStructure = 52;
constexpr std::uint16_t kLaneMarking = 60;
constexpr std::uint16_t kVegetation = 70;
constexpr std::uint16_t kTrunk = 71;
constexpr std::uint16_t kTerrain = 72;
constexpr std::uint16_t kPole = 80;
constexpr std::uint16_t kTrafficSign = 81;
constexpr std::uint16_t kOtherObject = 99;
constexpr std::uint16_t kMovingCar = 252;
constexpr std::uint16_t kMovingPerson = 254;
constexpr std::uint16_t kMovingBus = 257;
constexpr std::uint16_t kMovingTruck = 258;

/// The moving-object id SemanticKITTI gives a movable class in motion (car 10 → 252, …); other
/// ids are returned unchanged.
constexpr std::uint16_t moving_id(std::uint16_t id) {
  switch (id) {
    case kCar: return kMovingCar;
    case kPerson: return kMovingPerson;
    case kBus: return kMovingBus;
    case kTruck: return kMovingTruck;
    case kOtherVehicle: return 259;
    default: return id;
  }
}

/// Diffuse reflectivity (0–255 scale of the intensity model) of a material with that id.
constexpr std::uint8_t reflectivity(std::uint16_t id) {
  switch (id) {
    case kRoad: return 22;
    case kParking: return 24;
    case kSidewalk: return 38;
    case kLaneMarking: return 120;
    case kTerrain: return 30;
    case kBuilding: return 45;
    case kFence: return 40;
    case kOtherStructure: return 45;
    case kVegetation: return 35;
    case kTrunk: return 28;
    case kPole: return 50;
    case kTrafficSign: return 200;  // retro-reflective
    case kPerson: return 30;
    default: return 40;  // vehicles: varied per object around this
  }
}

}  // namespace steadymap::sim::kitti
