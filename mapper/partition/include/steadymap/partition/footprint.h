#pragma once
// The oriented footprint of an object's points on the ground plane: the search-based rectangle
// fitting of Zhang et al. 2017, "Efficient L-shape fitting for vehicle detection using laser
// scanners" (IEEE Intelligent Vehicles Symposium), with their closeness criterion (Algorithm 4).
// A laser sees one or two sides of a box-shaped object, an L; for every heading θ in [0, π/2) the
// points are projected on the rectangle's edge directions e1 = (cos θ, sin θ), e2 = (−sin θ, cos θ),
// and the heading whose nearer edges lie closest to the points wins. The rectangle's sides are then
// the extents of the projections: the visible part of the object (an object seen from one side
// shows only part of its length).
#include <vector>

#include <Eigen/Core>

namespace steadymap {

struct Footprint {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< Of the rectangle [m, frame of the points].
  double heading = 0.0;  ///< Direction of the long side [rad, in [0, π)].
  double length = 0.0;   ///< Long side [m].
  double width = 0.0;    ///< Short side [m].
};

/// Fits the rectangle to horizontal points (any frame) [m]; angle_step [rad] is the search
/// resolution (Zhang et al. use 1°). Fewer than 2 points give a zero-size footprint at the point.
Footprint fit_footprint(const std::vector<Eigen::Vector2f>& points_xy, double angle_step = 0.017453292519943295);

}  // namespace steadymap
