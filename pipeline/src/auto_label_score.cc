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

}  // namespace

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
         ratio_cell(a.labelled_vehicle_car, a.labelled_vehicle, "%.3f") + " |\n";
}

}  // namespace steadymap
