#pragma once
// The auto labels (partition/auto_labels.h) scored against reference labels (LabelAgreement,
// partition/label_agreement.h) on a real SemanticKITTI scan or a simulated traversal, as the build
// computes them.
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/partition/label_agreement.h"
#include "steadymap/partition/label_table.h"
#include "steadymap/pipeline/mapper_config.h"
#include "steadymap/pipeline/partition_score.h"

namespace steadymap {

/// Height of the KITTI Velodyne above the road [m] (KITTI setup: HDL-64E mounted at 1.73 m).
constexpr double kKittiSensorHeight = 1.73;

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
