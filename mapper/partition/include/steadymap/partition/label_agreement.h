#pragma once
// How far a scan's labels (the auto labeller's, or a network's) agree with reference SemanticKITTI
// ids, point by point (CONVENTIONS §2; the targets of the label-free partition, docs/RESULTS.md §9):
// the recall of every vehicle id (10–20, the moving vehicles 252, 256–259) and of cars (10; moving
// cars, 252, apart), the precision of the points labelled vehicle (auto_label::kCar), and static
// precision and recall (static = ids 40–99; labelled static = the label table's static class).
// Reference ids 0 (unlabeled) and 1 (outlier) are left out of every count; labels and reference
// keep their upper 16 bits (instance ids) out. The reference is a real scan's SemanticKITTI labels
// or a simulated traversal's truth ids. Also the rings of a KITTI scan, to thin 64 beams to 32.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

class LabelTable;

struct LabelAgreement {
  std::uint64_t points = 0;                                       ///< Scored points.
  std::uint64_t vehicle = 0, vehicle_found = 0;                   ///< Reference vehicle; of them labelled vehicle.
  std::uint64_t car = 0, car_found = 0;                           ///< Reference car (10); of them labelled vehicle.
  std::uint64_t moving_car = 0, moving_car_found = 0;             ///< Reference moving car (252); of them labelled vehicle.
  std::uint64_t labelled_vehicle = 0, labelled_vehicle_true = 0;  ///< Labelled vehicle; of them reference vehicle.
  std::uint64_t labelled_vehicle_car = 0;                         ///< Of the labelled vehicle, reference car or moving car.
  std::uint64_t labelled_static = 0, labelled_static_true = 0;    ///< Labelled static; of them reference static.
  std::uint64_t truth_static = 0;                                 ///< Reference static.
  double vehicle_recall() const;
  double vehicle_precision() const;
  double car_recall() const;
  double moving_car_recall() const;
  /// Of the points labelled vehicle, the share that are cars (10 or 252).
  double car_precision() const;
  double static_precision() const;
  double static_recall() const;
  LabelAgreement& operator+=(const LabelAgreement& o);
};

/// True for SemanticKITTI vehicle ids: car, bicycle, bus, motorcycle, on-rails, truck, other
/// vehicle (10–20) and the moving car, on-rails, bus, truck, other vehicle (252, 256–259).
bool is_vehicle_id(std::uint32_t id);

/// Adds one scan: labels against reference (one per point, same order); `table` says which labels
/// are static. Throws InputError when the counts differ.
void tally_agreement(const std::vector<std::uint32_t>& labels, const std::vector<std::uint32_t>& reference,
                     const LabelTable& table, LabelAgreement* agreement);

/// The ring of every point of a KITTI Velodyne scan (HDL-64E, points in firing order, ring after
/// ring, each ring sweeping the bearing atan2(y, x) from 0 up through ±π back to 0): a ring ends
/// where the bearing, after its jump from +π to −π behind the car, turns from negative to ≥ 0.
std::vector<int> kitti_rings(const std::vector<Eigen::Vector3f>& points_sensor);

}  // namespace steadymap
