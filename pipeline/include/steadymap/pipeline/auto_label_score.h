#pragma once
// How far auto labels (partition/auto_labels.h) agree with reference labels, point by point, on
// SemanticKITTI ids (CONVENTIONS §2): the recall of car points (10; moving cars, 252, apart) and the
// precision of the points the labels call static (truly static: 40–99). Points whose reference is
// 0 (unlabeled) or 1 (outlier) are left out of every count. The reference is a real scan's
// SemanticKITTI labels or a simulated traversal's truth ids.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/partition/label_table.h"
#include "steadymap/pipeline/mapper_config.h"
#include "steadymap/pipeline/partition_score.h"

namespace steadymap {

/// Height of the KITTI Velodyne above the road [m] (KITTI setup: HDL-64E mounted at 1.73 m).
constexpr double kKittiSensorHeight = 1.73;

struct LabelAgreement {
  std::uint64_t points = 0;                              ///< Scored points (reference not 0 or 1).
  std::uint64_t car = 0, car_found = 0;                  ///< Reference car (10); of them labelled car.
  std::uint64_t moving_car = 0, moving_car_found = 0;    ///< Reference moving-car (252); of them labelled car.
  std::uint64_t person = 0, person_found = 0;            ///< Reference person (30, 254); of them labelled person.
  std::uint64_t labelled_car = 0, labelled_car_true = 0; ///< Labelled car; of them reference car or moving-car.
  std::uint64_t labelled_person = 0, labelled_person_true = 0;  ///< Labelled person; of them reference 30 or 254.
  std::uint64_t labelled_static = 0, labelled_static_true = 0;  ///< Labelled static (the table); of them reference 40–99.
  std::uint64_t truth_static = 0;                        ///< Reference 40–99 (static recall = labelled_static_true / this).
  double car_recall() const;
  double moving_car_recall() const;
  double static_precision() const;
  double static_recall() const;
  double car_precision() const;
  double person_recall() const;
  double person_precision() const;
  LabelAgreement& operator+=(const LabelAgreement& o);
};

/// Adds one scan: labels (the auto labels) against reference, point by point; `table` says which
/// labels are static. Throws InputError when the counts differ.
void tally_agreement(const std::vector<std::uint32_t>& labels, const std::vector<std::uint32_t>& reference,
                     const LabelTable& table, LabelAgreement* agreement);

/// The auto labeller (config.auto_labels with config.partition.dynamic's ground and clustering) on
/// one SemanticKITTI scan, scored against its .label file. The scan is x forward, y left, z up with
/// no pose: it is levelled by a rotation of π about x (z down, the partition's level frame).
LabelAgreement score_auto_labels_semantickitti(const std::string& bin_path, const std::string& label_path,
                                               const MapperConfig& config);

/// The labels of a simulated traversal (options.labels: auto for the auto labeller, as the build
/// computes them: deskewed with the odometry, mid-sweep) scored against its truth ids.
LabelAgreement score_labels_against_truth(const PartitionScoreOptions& options);

/// One table row per scored item: "name  points  car recall (n)  moving-car recall (n)  static
/// precision  static recall  car precision".
std::string label_agreement_header();
std::string label_agreement_row(const std::string& name, const LabelAgreement& a);

}  // namespace steadymap
