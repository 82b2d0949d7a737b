#pragma once
// Labels as a segmentation network would give them (SemanticKITTI uint32 per point, semantic id in
// the low 16 bits, instance 0): moving objects mostly keep their static id (car 10, not moving-car
// 252, as the paper observed for RandLA-Net), vehicle points near box edges bleed into building or
// vegetation, now and then a whole vehicle is missed, and a few static points become car.
#include <cstdint>
#include <vector>

#include "steadymap/simulator/lidar.h"

namespace steadymap::sim {

struct LabelNoiseConfig {
  double moving_static_id = 0.95;   ///< P(a moving object's point gets its static id: car 10, person 30)
  double edge_width = 0.25;         ///< m: vehicle points this close to a box edge are edge points
  double edge_confusion = 0.15;     ///< P(edge point of a vehicle labelled building 50 or vegetation 70)
  double vehicle_confusion = 0.015; ///< P(other vehicle point labelled building or vegetation)
  double object_miss = 0.01;        ///< P(all points of one vehicle in one scan labelled building)
  double person_confusion = 0.1;    ///< P(person point labelled pole 80 or vegetation 70)
  double static_as_car = 0.004;     ///< P(static point above the ground labelled car 10)
  double ground_confusion = 0.02;   ///< P(ground point labelled another ground class)
};

/// The returns of a scan in .bin order: ring by ring (laser 0 first), columns in azimuth order,
/// only returns with a range (range_raw > 0). Labels, truth and points all follow it.
std::vector<std::size_t> bin_order(const SimScan& scan);

/// Network-like labels in .bin order; `stream` seeds this scan's noise.
std::vector<std::uint32_t> network_labels(const SimScan& scan, const std::vector<std::size_t>& order,
                                          const LabelNoiseConfig& config, std::uint64_t stream);

}  // namespace steadymap::sim
