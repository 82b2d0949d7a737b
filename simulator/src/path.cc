#include "steadymap/simulator/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "steadymap/formats/core/pose.h"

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

LoopPath LoopPath::mapped(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& to) const {
  std::vector<Eigen::Vector2d> p(samples_.size());
  std::vector<double> s_new(samples_.size(), 0.0);
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    p[i] = to(samples_[i].p);
    if (i > 0) s_new[i] = s_new[i - 1] + (p[i] - p[i - 1]).norm();
  }
  // New arc length of old arc length s (samples every ds_, the last at length_).
  auto carried = [&](double s) {
    const double f = std::clamp(s / ds_, 0.0, static_cast<double>(samples_.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(f), samples_.size() - 2);
    return s_new[i] + (f - static_cast<double>(i)) * (s_new[i + 1] - s_new[i]);
  };
  LoopPath out;
  out.ds_ = ds_;
  out.length_ = s_new.back();
  for (double s : turn_starts_) out.turn_starts_.push_back(carried(s));
  const std::size_t count = static_cast<std::size_t>(std::ceil(out.length_ / ds_));
  std::vector<Eigen::Vector2d> q(count + 1);
  std::size_t i = 0;
  for (std::size_t j = 0; j <= count; ++j) {
    const double s = std::min(j * ds_, out.length_);
    while (i + 2 < p.size() && s_new[i + 1] < s) ++i;
    const double len = s_new[i + 1] - s_new[i];
    const double w = len > 0.0 ? std::clamp((s - s_new[i]) / len, 0.0, 1.0) : 0.0;
    q[j] = (1.0 - w) * p[i] + w * p[i + 1];
  }
  // Headings by central differences round the loop (q[count] is q[0] again, or close to it);
  // curvature as the change of heading over ±0.5 m.
  const std::size_t n = count;  // distinct samples 0 … count − 1
  auto wrap = [&](std::ptrdiff_t k) { return static_cast<std::size_t>(((k % static_cast<std::ptrdiff_t>(n)) + n) % n); };
  std::vector<double> heading(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d d = q[wrap(static_cast<std::ptrdiff_t>(j) + 1)] - q[wrap(static_cast<std::ptrdiff_t>(j) - 1)];
    heading[j] = std::atan2(d.y(), d.x());
  }
  const std::ptrdiff_t k = std::max<std::ptrdiff_t>(1, std::lround(0.5 / ds_));
  out.samples_.resize(count + 1);
  for (std::size_t j = 0; j <= count; ++j) {
    const std::size_t jj = j % n;
    PathSample& smp = out.samples_[j];
    smp.p = q[j];
    smp.heading = heading[jj];
    smp.curvature = wrap_angle(heading[wrap(static_cast<std::ptrdiff_t>(jj) + k)] - heading[wrap(static_cast<std::ptrdiff_t>(jj) - k)]) /
                    (2.0 * static_cast<double>(k) * ds_);
  }
  return out;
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
