#include "steadymap/partition/label_agreement.h"

#include <cmath>
#include <string>

#include "steadymap/formats/core/error.h"
#include "steadymap/partition/auto_labels.h"
#include "steadymap/partition/label_table.h"

namespace steadymap {
namespace {

double ratio(std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }
bool is_static_id(std::uint32_t id) { return id >= 40 && id <= 99; }

}  // namespace

double LabelAgreement::vehicle_recall() const { return ratio(vehicle_found, vehicle); }
double LabelAgreement::vehicle_precision() const { return ratio(labelled_vehicle_true, labelled_vehicle); }
double LabelAgreement::car_recall() const { return ratio(car_found, car); }
double LabelAgreement::moving_car_recall() const { return ratio(moving_car_found, moving_car); }
double LabelAgreement::car_precision() const { return ratio(labelled_vehicle_car, labelled_vehicle); }
double LabelAgreement::static_precision() const { return ratio(labelled_static_true, labelled_static); }
double LabelAgreement::static_recall() const { return ratio(labelled_static_true, truth_static); }

LabelAgreement& LabelAgreement::operator+=(const LabelAgreement& o) {
  points += o.points;
  vehicle += o.vehicle, vehicle_found += o.vehicle_found;
  car += o.car, car_found += o.car_found;
  moving_car += o.moving_car, moving_car_found += o.moving_car_found;
  labelled_vehicle += o.labelled_vehicle, labelled_vehicle_true += o.labelled_vehicle_true;
  labelled_vehicle_car += o.labelled_vehicle_car;
  labelled_static += o.labelled_static, labelled_static_true += o.labelled_static_true;
  truth_static += o.truth_static;
  return *this;
}

bool is_vehicle_id(std::uint32_t id) { return (id >= 10 && id <= 20) || id == 252 || (id >= 256 && id <= 259); }

void tally_agreement(const std::vector<std::uint32_t>& labels, const std::vector<std::uint32_t>& reference, const LabelTable& table,
                     LabelAgreement* a) {
  if (labels.size() != reference.size()) {
    throw InputError("label agreement: " + std::to_string(labels.size()) + " labels for " + std::to_string(reference.size()) +
                     " reference labels");
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::uint32_t truth = reference[i] & 0xFFFFu, id = labels[i] & 0xFFFFu;
    if (truth <= 1) continue;
    ++a->points;
    const bool vehicle = id == auto_label::kCar, truth_vehicle = is_vehicle_id(truth);
    a->vehicle += truth_vehicle, a->vehicle_found += truth_vehicle && vehicle;
    a->car += truth == 10, a->car_found += truth == 10 && vehicle;
    a->moving_car += truth == 252, a->moving_car_found += truth == 252 && vehicle;
    a->labelled_vehicle += vehicle, a->labelled_vehicle_true += vehicle && truth_vehicle;
    a->labelled_vehicle_car += vehicle && (truth == 10 || truth == 252);
    const bool called_static = table.class_of(id) == DynamicClass::kStatic;
    a->labelled_static += called_static, a->labelled_static_true += called_static && is_static_id(truth);
    a->truth_static += is_static_id(truth);
  }
}

std::vector<int> kitti_rings(const std::vector<Eigen::Vector3f>& p) {
  std::vector<int> ring(p.size(), 0);
  int r = 0;
  bool behind = false;  // the ring has passed its jump from +π to −π
  double previous = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double bearing = std::atan2(p[i].y(), p[i].x());
    if (i > 0 && bearing - previous < -3.141592653589793) behind = true;
    else if (i > 0 && behind && previous < 0.0 && bearing >= 0.0) ++r, behind = false;
    ring[i] = r;
    previous = bearing;
  }
  return ring;
}

}  // namespace steadymap
