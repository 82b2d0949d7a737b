#pragma once
// Object clusters for the dynamic filter: the non-ground points between min_height and max_height
// above the ground are projected onto a horizontal grid; occupied grid cells that touch (8-
// neighbourhood) form one cluster. Projecting first keeps the sparse rings of a distant car in
// one cluster, where a 3D Euclidean clustering with a tolerance under the ring spacing splits it
// ring by ring. Points up to column_height above the ground join the cluster of their grid cell,
// and lower points (a car's wheels, a person's feet, which ground removal takes for ground) join
// the cluster whose object points occupy their foot_cell_size cell, or, when labelled movable, the
// movable cluster occupying their cell_size cell. Fragments smaller than
// min_points join a movable cluster within join_distance.
// O(N) with a flat hash grid; deterministic (clusters numbered by their first point).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace steadymap {

struct ClusterConfig {
  double cell_size = 0.4;       ///< Grid cell edge; cells that touch are connected [m] (finer parts a moving car from the parked ones beside it).
  double min_height = 0.25;     ///< Lowest clustered point above the ground [m].
  double max_height = 2.5;      ///< Highest point that can seed or connect cells [m].
  double column_height = 4.5;   ///< Points up to this join their cell's cluster [m] (bus and truck tops).
  double foot_cell_size = 0.25; ///< Points below min_height join a cluster holding points in this fine cell [m]; 0 = never.
  double foot_depth = 2.5;      ///< ... if at most this far below the ground line [m] (it may have climbed onto the object).
  double max_range = 60.0;      ///< Horizontal range limit of clustering [m].
  int min_points = 2;           ///< Smaller clusters are dropped (distant people are a few points) ...
  double join_distance = 1.0;   ///< ... unless a movable cluster of min_points lies this close: they join it [m].
  double max_extent = 14.0;     ///< Clusters with a longer horizontal bounding-box side are not objects [m].
  std::string validate() const;
};

struct Cluster {
  std::uint32_t points = 0;
  Eigen::Vector3d centroid_level = Eigen::Vector3d::Zero();  ///< Mean of its points [m, level frame].
  Eigen::Vector2d min_xy = Eigen::Vector2d::Zero(), max_xy = Eigen::Vector2d::Zero();  ///< Bounds [m, level frame].
};

/// Clusters points in the level frame (origin at the sensor, world axes, z down); hag = height of
/// each point above the ground (NaN = unknown, never clustered). With labels, `movable` (1 = the
/// point's label is movable) keeps movable-labelled cells apart from the others, so a person next
/// to a wall is not merged with it; other points lying on a movable object (in one of its fine
/// cells) join it. nullptr = no labels. cluster_of[i] = index into *clusters, or −1.
void cluster_points(const std::vector<Eigen::Vector3f>& p_level, const std::vector<float>& hag,
                    const std::vector<std::uint8_t>* movable, const ClusterConfig& config,
                    std::vector<std::int32_t>* cluster_of, std::vector<Cluster>* clusters);

}  // namespace steadymap
