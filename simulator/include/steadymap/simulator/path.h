#pragma once
// Closed driving lines in frame L: a polygon of street corners, shifted into a lane and with the
// corners rounded into circular arcs, sampled densely by arc length. Heading is the yaw in L
// (from x towards y, i.e. clockwise seen from above, as in the NED vehicle frame); curvature > 0
// turns right.
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace steadymap::sim {

struct PathSample {
  Eigen::Vector2d p{0.0, 0.0};  ///< m, frame L
  double heading = 0.0;         ///< rad, yaw in L
  double curvature = 0.0;       ///< 1/m, > 0 turning right
};

class LoopPath {
 public:
  LoopPath() = default;
  /// The closed line through `corners` (frame L, in driving order, at least 3 non-collinear),
  /// shifted `left_offset` m to the left of the direction of travel, corners rounded with
  /// radius_left (left turns) or radius_right (right turns), sampled every ds metres. s = 0 is the
  /// end of the first corner's arc. Throws std::invalid_argument on a degenerate polygon.
  static LoopPath through(const std::vector<Eigen::Vector2d>& corners, double left_offset, double radius_left,
                          double radius_right, double ds = 0.05);
  /// This path carried through a smooth one-to-one map of the plane (`to` takes a point of this
  /// path's frame to the new frame), resampled every ds by the new arc length; headings and
  /// curvatures are those of the mapped line, turn starts follow their points.
  LoopPath mapped(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& to) const;
  double length() const { return length_; }
  /// The pose at arc length s (wrapped into [0, length)).
  PathSample at(double s) const;
  /// Arc length of the point of the path nearest to p (frame L).
  double project(const Eigen::Vector2d& p) const;
  /// Arc length at which each rounded corner starts, in the order of `corners` after the first.
  const std::vector<double>& turn_starts() const { return turn_starts_; }

 private:
  std::vector<PathSample> samples_;
  std::vector<double> turn_starts_;
  double ds_ = 0.05;
  double length_ = 0.0;
};

/// Left unit vector of a heading in L: (sin h, −cos h).
Eigen::Vector2d left_of(double heading);

}  // namespace steadymap::sim
