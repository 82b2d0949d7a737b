#include "steadymap/simulator/path.h"

#include <cmath>
#include <stdexcept>

#include "steadymap/formats/pose.h"

namespace steadymap::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Eigen::Vector2d> drop_collinear(const std::vector<Eigen::Vector2d>& in) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = (in[i] - in[(i + n - 1) % n]).normalized();
    const Eigen::Vector2d b = (in[(i + 1) % n] - in[i]).normalized();
    if (std::abs(cross(a, b)) > 1e-6 || a.dot(b) < 0) out.push_back(in[i]);
  }
  return out;
}

struct Piece {
  Eigen::Vector2d start;
  double heading, curvature, length;
};

}  // namespace

Eigen::Vector2d left_of(double heading) { return {std::sin(heading), -std::cos(heading)}; }

namespace {

// Corners of the polygon shifted left_offset to the left of each segment (intersections of the
// shifted segment lines); dir[i] is the direction of segment i (c[i] → c[i+1]).
std::vector<Eigen::Vector2d> offset_corners(const std::vector<Eigen::Vector2d>& c, const std::vector<Eigen::Vector2d>& dir,
                                            double left_offset) {
  const std::size_t n = c.size();
  std::vector<Eigen::Vector2d> corner(n);
  for (std::size_t i = 0; i < n; ++i) {  // corner i joins segment i−1 and segment i
    const Eigen::Vector2d& u1 = dir[(i + n - 1) % n];
    const Eigen::Vector2d& u2 = dir[i];
    const Eigen::Vector2d A = c[i] + left_offset * left_of(std::atan2(u1.y(), u1.x()));
    const Eigen::Vector2d B = c[i] + left_offset * left_of(std::atan2(u2.y(), u2.x()));
    corner[i] = A + cross(B - A, u2) / cross(u1, u2) * u1;  // A + a·u1 lies on B + b·u2
  }
  return corner;
}

// Straight, arc, straight, arc, …: the straight after corner k, then the arc of corner k+1.
std::vector<Piece> pieces_of(const std::vector<Eigen::Vector2d>& corner, const std::vector<Eigen::Vector2d>& dir,
                             double radius_left, double radius_right) {
  const std::size_t n = corner.size();
  std::vector<double> tangent(n), turn(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& u1 = dir[(i + n - 1) % n];
    turn[i] = std::atan2(cross(u1, dir[i]), u1.dot(dir[i]));
    tangent[i] = (turn[i] > 0 ? radius_right : radius_left) * std::tan(0.5 * std::abs(turn[i]));
  }
  std::vector<Piece> pieces;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (k + 1) % n;
    const Eigen::Vector2d from = corner[k] + tangent[k] * dir[k];
    const Eigen::Vector2d to = corner[i] - tangent[i] * dir[k];
    const double straight = (to - from).dot(dir[k]);
    if (straight < 0) throw std::invalid_argument("LoopPath: street too short for its corner radii");
    const double h = std::atan2(dir[k].y(), dir[k].x());
    pieces.push_back({from, h, 0.0, straight});
    const double radius = turn[i] > 0 ? radius_right : radius_left;
    pieces.push_back({to, h, (turn[i] > 0 ? 1.0 : -1.0) / radius, radius * std::abs(turn[i])});
  }
  return pieces;
}

PathSample sample_piece(const Piece& pc, double u) {
  PathSample smp;
  smp.curvature = pc.curvature;
  smp.heading = pc.heading + pc.curvature * u;
  if (pc.curvature == 0.0) {
    smp.p = pc.start + u * Eigen::Vector2d(std::cos(pc.heading), std::sin(pc.heading));
  } else {
    const double r = 1.0 / pc.curvature;
    smp.p = pc.start + r * Eigen::Vector2d(std::sin(smp.heading) - std::sin(pc.heading), -std::cos(smp.heading) + std::cos(pc.heading));
  }
  return smp;
}

}  // namespace

LoopPath LoopPath::through(const std::vector<Eigen::Vector2d>& input, double left_offset, double radius_left,
                           double radius_right, double ds) {
  const std::vector<Eigen::Vector2d> c = drop_collinear(input);
  const std::size_t n = c.size();
  if (n < 3) throw std::invalid_argument("LoopPath: need at least 3 non-collinear corners");
  std::vector<Eigen::Vector2d> dir(n);
  for (std::size_t i = 0; i < n; ++i) dir[i] = (c[(i + 1) % n] - c[i]).normalized();
  const std::vector<Piece> pieces = pieces_of(offset_corners(c, dir, left_offset), dir, radius_left, radius_right);
  LoopPath path;
  path.ds_ = ds;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k % 2 == 1) path.turn_starts_.push_back(path.length_);
    path.length_ += pieces[k].length;
  }
  const std::size_t count = static_cast<std::size_t>(std::ceil(path.length_ / ds));
  path.samples_.reserve(count + 1);
  std::size_t piece = 0;
  double piece_start = 0.0;
  for (std::size_t j = 0; j <= count; ++j) {
    const double s = std::min(j * ds, path.length_);
    while (piece + 1 < pieces.size() && s > piece_start + pieces[piece].length) piece_start += pieces[piece++].length;
    path.samples_.push_back(sample_piece(pieces[piece], s - piece_start));
  }
  return path;
}

PathSample LoopPath::at(double s) const {
  s = std::fmod(s, length_);
  if (s < 0) s += length_;
  const double f = s / ds_;
  const std::size_t i = std::min(static_cast<std::size_t>(f), samples_.size() - 2);
  const double w = f - static_cast<double>(i);
  const PathSample& a = samples_[i];
  const PathSample& b = samples_[i + 1];
  PathSample out;
  out.p = (1 - w) * a.p + w * b.p;
  out.heading = a.heading + w * wrap_angle(b.heading - a.heading);
  out.curvature = w < 0.5 ? a.curvature : b.curvature;
  return out;
}

double LoopPath::project(const Eigen::Vector2d& p) const {
  double best = 1e300, s_best = 0.0;
  for (std::size_t i = 0; i < samples_.size(); i += 4) {
    const double d = (samples_[i].p - p).squaredNorm();
    if (d < best) {
      best = d;
      s_best = i * ds_;
    }
  }
  return std::min(s_best, length_);
}

}  // namespace steadymap::sim
