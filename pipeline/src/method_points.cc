// The paper's four localisation methods (method_points.h).
#include "steadymap/pipeline/method_points.h"

#include "steadymap/formats/error.h"

namespace steadymap {

LocalizeMethod parse_localize_method(const std::string& name) {
  if (name == "baseline") return LocalizeMethod::kBaseline;
  if (name == "filtered") return LocalizeMethod::kFiltered;
  if (name == "static") return LocalizeMethod::kStatic;
  if (name == "combined") return LocalizeMethod::kCombined;
  throw InputError("--method: expected baseline, filtered, static or combined, found '" + name + "'");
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

bool method_uses_labels(LocalizeMethod method) { return method != LocalizeMethod::kBaseline; }

PartitionConfig partition_for(LocalizeMethod method, const MapperConfig& mapper) {
  PartitionConfig p = mapper.partition;
  p.semantic_filter = method == LocalizeMethod::kStatic || method == LocalizeMethod::kCombined;
  p.dynamic_filter = method == LocalizeMethod::kFiltered || method == LocalizeMethod::kCombined;
  return p;
}

namespace {

ClassSet kept_classes(LocalizeMethod method) {
  if (method == LocalizeMethod::kBaseline) return ClassSet::all();
  if (method == LocalizeMethod::kFiltered) return ClassSet::parse("S,E");
  return ClassSet::static_only();
}

}  // namespace

MethodPoints::MethodPoints(LocalizeMethod method, const MapperConfig& mapper) : keep_(kept_classes(method)) {
  if (method != LocalizeMethod::kBaseline) {
    const LabelTable table = mapper.label_table.empty() ? LabelTable::semantickitti() : LabelTable::load(mapper.label_table);
    partitioner_ = std::make_unique<Partitioner>(partition_for(method, mapper), table);
  }
}

const std::vector<Eigen::Vector3f>& MethodPoints::select(const Traversal& t, const VelodyneScan& scan,
                                                         const std::vector<Eigen::Vector3f>& points_velo,
                                                         const Eigen::Isometry3d& T_world_velo) {
  stats_ = {};
  if (!partitioner_) {
    classes_.assign(points_velo.size(), DynamicClass::kStatic);
    return points_velo;
  }
  // The labels for both filters: the semantic filter's classes and, in `filtered` as in
  // `combined`, the dynamic filter's movability and motion evidence (as partition-score and the
  // build run it).
  labels_ = t.read_scan_labels(scan.stamp_us, scan.size());
  const PartitionScan ps{scan.stamp_us, &points_velo, &labels_, T_world_velo};
  partitioner_->classify(ps, &classes_, &stats_);
  kept_.clear();
  for (std::size_t i = 0; i < points_velo.size(); ++i) {
    if (keep_.contains(classes_[i])) kept_.push_back(points_velo[i]);
  }
  return kept_;
}

}  // namespace steadymap
