#include "steadymap/pipeline/auto_label_score.h"

#include <cstdio>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/converters/truth.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/partition/auto_labels.h"
#include "steadymap/pipeline/build_plan.h"
#include "steadymap/pipeline/scan_preparer.h"

namespace steadymap {
namespace {

double ratio(std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }
bool is_person(std::uint32_t id) { return id == 30 || id == 254; }
bool is_static_id(std::uint32_t id) { return id >= 40 && id <= 99; }

}  // namespace

double LabelAgreement::car_recall() const { return ratio(car_found, car); }
double LabelAgreement::moving_car_recall() const { return ratio(moving_car_found, moving_car); }
double LabelAgreement::static_precision() const { return ratio(labelled_static_true, labelled_static); }
double LabelAgreement::static_recall() const { return ratio(labelled_static_true, truth_static); }
double LabelAgreement::car_precision() const { return ratio(labelled_car_true, labelled_car); }
double LabelAgreement::person_recall() const { return ratio(person_found, person); }
double LabelAgreement::person_precision() const { return ratio(labelled_person_true, labelled_person); }

LabelAgreement& LabelAgreement::operator+=(const LabelAgreement& o) {
  points += o.points;
  car += o.car, car_found += o.car_found;
  moving_car += o.moving_car, moving_car_found += o.moving_car_found;
  person += o.person, person_found += o.person_found;
  labelled_car += o.labelled_car, labelled_car_true += o.labelled_car_true;
  labelled_person += o.labelled_person, labelled_person_true += o.labelled_person_true;
  labelled_static += o.labelled_static, labelled_static_true += o.labelled_static_true;
  truth_static += o.truth_static;
  return *this;
}

void tally_agreement(const std::vector<std::uint32_t>& labels, const std::vector<std::uint32_t>& reference,
                     const LabelTable& table, LabelAgreement* a) {
  if (labels.size() != reference.size()) {
    throw InputError("auto label score: " + std::to_string(labels.size()) + " labels for " + std::to_string(reference.size()) +
                     " reference labels");
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::uint32_t truth = semantic_of(reference[i]), id = semantic_of(labels[i]);
    if (truth <= 1) continue;
    ++a->points;
    const bool car = id == auto_label::kCar, person = id == auto_label::kPerson;
    const bool truth_car = truth == 10 || truth == 252;
    a->car += truth == 10, a->car_found += truth == 10 && car;
    a->moving_car += truth == 252, a->moving_car_found += truth == 252 && car;
    a->person += is_person(truth), a->person_found += is_person(truth) && person;
    a->labelled_car += car, a->labelled_car_true += car && truth_car;
    a->labelled_person += person, a->labelled_person_true += person && is_person(truth);
    const bool called_static = table.class_of(id) == DynamicClass::kStatic;
    a->labelled_static += called_static, a->labelled_static_true += called_static && is_static_id(truth);
    a->truth_static += is_static_id(truth);
  }
}

LabelAgreement score_auto_labels_semantickitti(const std::string& bin_path, const std::string& label_path,
                                               const MapperConfig& config) {
  const SemanticKittiScan scan = read_semantickitti_bin(bin_path);
  const std::vector<std::uint32_t> reference = read_labels(label_path, scan.size());
  // KITTI's z up → the level frame's z down: a rotation of π about x (x forward, y right, z down).
  Eigen::Isometry3d T_level_sensor = Eigen::Isometry3d::Identity();
  T_level_sensor.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix();
  AutoLabeller labeller(config.auto_labels, config.partition.dynamic.ground, config.partition.dynamic.cluster);
  std::vector<std::uint32_t> labels;
  labeller.label(scan.points_sensor, T_level_sensor, &labels);
  LabelAgreement a;
  tally_agreement(labels, reference, LabelTable::semantickitti(), &a);
  return a;
}

LabelAgreement score_labels_against_truth(const PartitionScoreOptions& o) {
  BuildOptions bo = scoring_build_options(o);
  bo.config.partition.semantic_filter = bo.config.partition.dynamic_filter = false;  // the labels only
  const build::Plan plan = build::make_plan(bo);
  build::ScanPreparer preparer(plan, bo.config, LabelTable::semantickitti());
  const LabelTable table = o.config.label_table.empty() ? LabelTable::semantickitti() : LabelTable::load(o.config.label_table);
  LabelAgreement a;
  build::PreparedScan ps;
  for (std::uint64_t g = 0; g < plan.total_scans; ++g) {
    preparer.prepare(g, false, &ps);
    tally_agreement(ps.labels, read_scan_truth(truth_classes_path(o.traversal, ps.stamp_us), ps.labels.size()).ids, table, &a);
  }
  return a;
}

std::string label_agreement_header() {
  return "| scan | points | car recall (10) | moving-car recall (252) | static precision | static recall | car precision |\n"
         "|---|---|---|---|---|---|---|\n";
}

namespace {

/// "0.918 (3453)", or "– (0)" without reference points.
std::string recall_cell(std::uint64_t found, std::uint64_t total) {
  char buf[64];
  if (total == 0) return "– (0)";
  std::snprintf(buf, sizeof buf, "%.3f (%llu)", ratio(found, total), static_cast<unsigned long long>(total));
  return buf;
}

std::string ratio_cell(std::uint64_t a, std::uint64_t b, const char* format) {
  char buf[32];
  if (b == 0) return "–";
  std::snprintf(buf, sizeof buf, format, ratio(a, b));
  return buf;
}

}  // namespace

std::string label_agreement_row(const std::string& name, const LabelAgreement& a) {
  return "| " + name + " | " + std::to_string(a.points) + " | " + recall_cell(a.car_found, a.car) + " | " +
         recall_cell(a.moving_car_found, a.moving_car) + " | " + ratio_cell(a.labelled_static_true, a.labelled_static, "%.4f") +
         " | " + ratio_cell(a.labelled_static_true, a.truth_static, "%.3f") + " | " +
         ratio_cell(a.labelled_car_true, a.labelled_car, "%.3f") + " |\n";
}

}  // namespace steadymap
