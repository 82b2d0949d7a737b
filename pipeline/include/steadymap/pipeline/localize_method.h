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

#include "steadymap/formats/core/dynamic_class.h"
#include "steadymap/formats/core/pose.h"
#include "steadymap/partition/label_table.h"
#include "steadymap/partition/partition.h"

namespace steadymap {

/// Table I: which points each method keeps (δz) and which filters find them.
enum class LocalizeMethod {
  kBaseline,  ///< all points, no filter ({S, E, D})
  kFiltered,  ///< dynamic filter (with the labels), keeps {S, E}
  kStatic,    ///< semantic filter, keeps {S}
  kCombined,  ///< both filters, keeps {S}
};
/// "baseline" | "filtered" | "static" | "combined"; InputError otherwise.
LocalizeMethod parse_localize_method(const std::string& name);
const char* to_string(LocalizeMethod method);
/// δz of the method.
ClassSet kept_classes(LocalizeMethod method);
/// True for every method but baseline: they need a label per point. The semantic filter (static,
/// combined) takes its classes from them; the dynamic filter (filtered, combined) takes movability
/// and motion evidence from them, as partition-score and the map build run it (paper §VI-D), so
/// `filtered` and `combined` make the same dynamic-filter decision on the same scan.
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
  /// T_world_sensor: its odometry pose; labels: one per point, needed by static and combined
  /// (InputError when missing) and used by filtered as the dynamic filter's movability and motion
  /// evidence (without them `filtered` runs the label-free motion filter: every cluster may move; the
  /// localize job always reads them).
  /// Ignored by the baseline. Returns the kept points (valid until the next call; the input itself
  /// for the baseline).
  const std::vector<Eigen::Vector3f>& select(Timestamp stamp_us, const std::vector<Eigen::Vector3f>& points_sensor,
                                             const Eigen::Isometry3d& T_world_sensor,
                                             const std::vector<std::uint32_t>* labels = nullptr);
  LocalizeMethod method() const { return method_; }
  /// Classes of the last selected scan's points (empty for the baseline).
  const std::vector<DynamicClass>& classes() const { return classes_; }
  /// What the dynamic filter found in the last selected scan (zero when the method runs none).
  const DynamicFilterStats& dynamic_stats() const { return stats_; }
  /// The method's partitioner; nullptr for the baseline.
  const Partitioner* partitioner() const { return partitioner_.get(); }

 private:
  LocalizeMethod method_;
  ClassSet keep_;
  std::unique_ptr<Partitioner> partitioner_;
  std::vector<DynamicClass> classes_;
  DynamicFilterStats stats_;
  std::vector<Eigen::Vector3f> kept_;
};

}  // namespace steadymap
