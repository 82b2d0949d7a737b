#include "steadymap/formats/io/tum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {

Trajectory read_tum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(located(path, "", "cannot open TUM trajectory file"));
  std::vector<StampedPose> poses;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double v[8];
    int count = 0;
    while (count < 8 && (ss >> v[count])) ++count;
    std::string rest;
    if (count != 8 || (ss >> rest)) {
      throw InputError(located(path, "line " + std::to_string(line_no),
                               "expected 8 numbers 'timestamp tx ty tz qx qy qz qw', found " + quote_input(line)));
    }
    for (double x : v) {
      if (!std::isfinite(x)) throw InputError(located(path, "line " + std::to_string(line_no), "expected finite numbers, found " + quote_input(line)));
    }
    // Microseconds as a 64-bit integer: a time stamp beyond ±9.2e12 s would overflow in the conversion.
    if (!(std::abs(v[0]) < 9.2e12)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", v[0]);
      throw InputError(located(path, "line " + std::to_string(line_no),
                               std::string("expected a time stamp within ±9.2e12 s (microseconds in 64 bits), found ") + buf));
    }
    // Positions on Earth: squared distances of two such poses stay finite (ATE, interpolation).
    if (!(std::max({std::abs(v[1]), std::abs(v[2]), std::abs(v[3])}) <= kMaxCoordinate_m)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g", v[1], v[2], v[3]);
      throw InputError(located(path, "line " + std::to_string(line_no),
                               std::string("expected a position within ±1e8 m on every axis, found ") + buf));
    }
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw InputError(located(path, "line " + std::to_string(line_no), "expected a unit quaternion, found norm " + std::to_string(q.norm())));
    }
    StampedPose p;
    p.stamp_us = static_cast<Timestamp>(std::llround(v[0] * 1e6));
    p.T_world_body.linear() = q.normalized().toRotationMatrix();
    p.T_world_body.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(p);
  }
  return Trajectory(std::move(poses), path);
}

void write_tum(const std::string& path, const Trajectory& trajectory) {
  write_text_atomically(path, [&](std::ostream& out) {
    char buf[256];
    for (const StampedPose& p : trajectory.poses()) {
      const Eigen::Quaterniond q(p.T_world_body.linear());
      const Eigen::Vector3d& t = p.T_world_body.translation();
      const long long s = p.stamp_us / 1000000, us = p.stamp_us % 1000000;
      std::snprintf(buf, sizeof buf, "%lld.%06lld %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", s, us < 0 ? -us : us, t.x(),
                    t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
      out << buf;
    }
  });
}

}  // namespace steadymap
