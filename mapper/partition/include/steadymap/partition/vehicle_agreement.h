#pragma once
// How far a scan's labels (the auto labeller's) agree with reference SemanticKITTI ids, point by
// point, for the targets of the label-free partition (docs/RESULTS.md §9): static precision and
// recall (static = ids 40–99; labelled static = the label table's static class), the recall of
// every vehicle id (10–20, the moving vehicles 252, 256–259) and the precision of the points
// labelled vehicle (auto_label::kCar). Reference ids 0 (unlabeled) and 1 (outlier) are left out.
// Also the rings of a KITTI scan, to thin a 64-beam scan to 32 beams.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

class LabelTable;

struct VehicleAgreement {
  std::uint64_t points = 0;                                     ///< Scored points.
  std::uint64_t vehicle = 0, vehicle_found = 0;                 ///< Reference vehicle; of them labelled vehicle.
  std::uint64_t labelled_vehicle = 0, labelled_vehicle_true = 0;  ///< Labelled vehicle; of them reference vehicle.
  std::uint64_t labelled_static = 0, labelled_static_true = 0;  ///< Labelled static; of them reference static.
  std::uint64_t truth_static = 0;                               ///< Reference static.
  double vehicle_recall() const;
  double vehicle_precision() const;
  double static_precision() const;
  double static_recall() const;
  VehicleAgreement& operator+=(const VehicleAgreement& o);
};

/// True for SemanticKITTI vehicle ids: car, bicycle, bus, motorcycle, on-rails, truck, other
/// vehicle (10–20) and the moving car, on-rails, bus, truck, other vehicle (252, 256–259).
bool is_vehicle_id(std::uint32_t id);

/// Adds one scan: labels against reference (one per point, same order; upper 16 bits ignored).
/// Throws InputError when the counts differ.
void tally_vehicles(const std::vector<std::uint32_t>& labels, const std::vector<std::uint32_t>& reference, const LabelTable& table,
                    VehicleAgreement* agreement);

/// The ring of every point of a KITTI Velodyne scan (HDL-64E, points in firing order, ring after
/// ring, each ring sweeping the bearing atan2(y, x) from 0 up through ±π back to 0): a ring ends
/// where the bearing, after its jump from +π to −π behind the car, turns from negative to ≥ 0.
std::vector<int> kitti_rings(const std::vector<Eigen::Vector3f>& points_sensor);

}  // namespace steadymap
