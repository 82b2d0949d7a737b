#pragma once
// The paper's four localisation methods (Table I) as a point filter an embedding program can use
// before NdtMcl::update: which classes a method keeps (δz) and which filters of the partition f_d
// (mapper/partition) find them. Part of the installed steadymap::localize target (with the
// localize config loader), which links the partition but not the map builder.
//
//   steadymap::MethodFilter filter(steadymap::LocalizeMethod::kFiltered);
//   const auto& kept = filter.select(stamp_us, points_velo, T_world_velo);   // then mcl.update(kept)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/dynamic_class.h"
#include "steadymap/formats/pose.h"
#include "steadymap/partition/label_table.h"
#include "steadymap/partition/partition.h"

namespace steadymap {

/// Table I: which points each method keeps (δz) and which filters find them.
enum class LocalizeMethod {
  kBaseline,  ///< all points, no filter ({S, E, D})
  kFiltered,  ///< dynamic filter, keeps {S, E}
  kStatic,    ///< semantic filter, keeps {S}
  kCombined,  ///< both filters, keeps {S}
};
/// "baseline" | "filtered" | "static" | "combined"; InputError otherwise.
LocalizeMethod parse_localize_method(const std::string& name);
const char* to_string(LocalizeMethod method);
/// δz of the method.
ClassSet kept_classes(LocalizeMethod method);
/// True for the methods with the semantic filter (static, combined): they need a label per point.
bool needs_labels(LocalizeMethod method);
/// The method's filters switched on over `base` (its dynamic-filter settings are kept).
PartitionConfig partition_for(LocalizeMethod method, const PartitionConfig& base = {});

/// The method's points of each scan. Keeps the dynamic filter's tracks between calls, so scans must
/// come in time order.
class MethodFilter {
 public:
  /// partition: the dynamic-filter settings (the mapper config's `partition`); table: the labels'
  /// classes. Throws InputError on a bad partition config.
  explicit MethodFilter(LocalizeMethod method, const PartitionConfig& partition = {},
                        const LabelTable& table = LabelTable::semantickitti());
  ~MethodFilter();
  MethodFilter(MethodFilter&&) noexcept;
  MethodFilter& operator=(MethodFilter&&) noexcept;

  /// points_sensor: one scan (deskewed, file order) in the sensor frame at stamp_us [m];
  /// T_world_sensor: its odometry pose; labels: one per point for the static and combined methods
  /// (nullptr otherwise; InputError when needed and missing). Returns the kept points (valid until
  /// the next call; the input itself for the baseline).
  const std::vector<Eigen::Vector3f>& select(Timestamp stamp_us, const std::vector<Eigen::Vector3f>& points_sensor,
                                             const Eigen::Isometry3d& T_world_sensor,
                                             const std::vector<std::uint32_t>* labels = nullptr);
  LocalizeMethod method() const { return method_; }
  /// Classes of the last selected scan's points (empty for the baseline).
  const std::vector<DynamicClass>& classes() const { return classes_; }

 private:
  LocalizeMethod method_;
  ClassSet keep_;
  std::unique_ptr<Partitioner> partitioner_;
  std::vector<DynamicClass> classes_;
  std::vector<Eigen::Vector3f> kept_;
};

}  // namespace steadymap
