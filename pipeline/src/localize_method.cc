#include "steadymap/pipeline/localize_method.h"

#include "steadymap/formats/core/error.h"

namespace steadymap {

LocalizeMethod parse_localize_method(const std::string& name) {
  if (name == "baseline") return LocalizeMethod::kBaseline;
  if (name == "filtered") return LocalizeMethod::kFiltered;
  if (name == "static") return LocalizeMethod::kStatic;
  if (name == "combined") return LocalizeMethod::kCombined;
  throw InputError("--method: expected baseline, filtered, static or combined, found " + quote_input(name));
}

const char* to_string(LocalizeMethod method) {
  switch (method) {
    case LocalizeMethod::kBaseline: return "baseline";
    case LocalizeMethod::kFiltered: return "filtered";
    case LocalizeMethod::kStatic: return "static";
    case LocalizeMethod::kCombined: return "combined";
  }
  return "?";
}

ClassSet kept_classes(LocalizeMethod method) {
  if (method == LocalizeMethod::kBaseline) return ClassSet::all();
  if (method == LocalizeMethod::kFiltered) return ClassSet::parse("S,E");
  return ClassSet::static_only();
}

bool needs_labels(LocalizeMethod method) { return method != LocalizeMethod::kBaseline; }

PartitionConfig partition_for(LocalizeMethod method, const PartitionConfig& base) {
  PartitionConfig p = base;
  p.semantic_filter = method == LocalizeMethod::kStatic || method == LocalizeMethod::kCombined;
  p.dynamic_filter = method == LocalizeMethod::kFiltered || method == LocalizeMethod::kCombined;
  return p;
}

MethodFilter::MethodFilter(LocalizeMethod method, const PartitionConfig& partition, const LabelTable& table)
    : method_(method), keep_(kept_classes(method)) {
  if (method != LocalizeMethod::kBaseline) partitioner_ = std::make_unique<Partitioner>(partition_for(method, partition), table);
}

MethodFilter::~MethodFilter() = default;
MethodFilter::MethodFilter(MethodFilter&&) noexcept = default;
MethodFilter& MethodFilter::operator=(MethodFilter&&) noexcept = default;

const std::vector<Eigen::Vector3f>& MethodFilter::select(Timestamp stamp_us, const std::vector<Eigen::Vector3f>& points_sensor,
                                                         const Eigen::Isometry3d& T_world_sensor,
                                                         const std::vector<std::uint32_t>* labels) {
  stats_ = {};
  if (!partitioner_) return points_sensor;
  const PartitionScan scan{stamp_us, &points_sensor, labels, T_world_sensor};
  partitioner_->classify(scan, &classes_, &stats_);
  kept_.clear();
  for (std::size_t i = 0; i < points_sensor.size(); ++i) {
    if (keep_.contains(classes_[i])) kept_.push_back(points_sensor[i]);
  }
  return kept_;
}

}  // namespace steadymap
