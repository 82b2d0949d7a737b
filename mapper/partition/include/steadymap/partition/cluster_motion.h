#pragma once
// How far a cluster moved between two scans, from its points rather than its centroid: a 2D
// translation-only ICP (nearest neighbours within a shrinking radius) that moves
// the previous scan's points of a track onto the current ones. Parts of an object that come into
// view have no correspondence and do not pull, so a parked car emerging from occlusion does not
// appear to move, as its centroid does.
#include <vector>

#include <Eigen/Core>

namespace steadymap {

struct Registration {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  ///< Motion of the points [m, world xy].
  double inlier_fraction = 0.0;                     ///< Share of `before` points matched at the end.
};

/// Registers `before` onto `after` (both horizontal positions in the world frame [m]) from the
/// initial shift, with correspondences within radius_start shrinking to radius_end over the first
/// half of the iterations. Stops early when an iteration moves less than 1 mm. line_weight > 0 adds
/// a point-to-line term (weight · n nᵀ with n the local normal of `after`): it removes the bias of
/// point-to-point matching towards no motion where points slide along a side, but also lets an
/// unresolved direction keep the initial shift.
Registration register_translation(const std::vector<Eigen::Vector2f>& before, const std::vector<Eigen::Vector2f>& after,
                                  const Eigen::Vector2d& initial, double radius_start = 1.0, double radius_end = 0.3,
                                  int iterations = 20, double line_weight = 0.0);

}  // namespace steadymap
