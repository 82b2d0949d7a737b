#pragma once
// The paper's four localisation methods (Table I): which points of a scan each keeps (δz) and
// which filters find them. One selector for `localize`; the dynamic filter it runs is the labelled
// one of `partition-score` and of the build (labels gate movability and are motion evidence),
// in `filtered` as in `combined`.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/traversal.h"
#include "steadymap/formats/dynamic_class.h"
#include "steadymap/partition/partition.h"
#include "steadymap/pipeline/mapper_config.h"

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
/// Every method but baseline reads the traversal's labels (the semantic filter's classes, the
/// dynamic filter's movability and motion evidence).
bool method_uses_labels(LocalizeMethod method);

/// The method's filters (Table I) over the mapper config's partition settings.
PartitionConfig partition_for(LocalizeMethod method, const MapperConfig& mapper);

/// The method's points of each scan, scans in time order (the dynamic filter tracks clusters).
class MethodPoints {
 public:
  MethodPoints(LocalizeMethod method, const MapperConfig& mapper);
  /// points_velo: the scan's points (deskewed, file order) in the Velodyne frame at its stamp;
  /// T_world_velo: the odometry pose there. Reads the scan's labels for every method but baseline
  /// (InputError when they are missing).
  const std::vector<Eigen::Vector3f>& select(const Traversal& t, const VelodyneScan& scan,
                                             const std::vector<Eigen::Vector3f>& points_velo,
                                             const Eigen::Isometry3d& T_world_velo);
  /// Of the last select(): the class of every point, and what the dynamic filter found (zero
  /// when the method runs no dynamic filter).
  const std::vector<DynamicClass>& classes() const { return classes_; }
  const DynamicFilterStats& dynamic_stats() const { return stats_; }
  /// nullptr for baseline.
  const Partitioner* partitioner() const { return partitioner_.get(); }

 private:
  ClassSet keep_;
  std::unique_ptr<Partitioner> partitioner_;
  std::vector<std::uint32_t> labels_;
  std::vector<DynamicClass> classes_;
  DynamicFilterStats stats_;
  std::vector<Eigen::Vector3f> kept_;
};

}  // namespace steadymap
