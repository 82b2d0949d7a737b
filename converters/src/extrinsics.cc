#include "steadymap/converters/extrinsics.h"

#include <cmath>
#include <filesystem>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/pose.h"
#include "text_reader.h"

namespace steadymap {

Eigen::Isometry3d read_extrinsics(const std::string& file) {
  detail::LineReader lines(file, "extrinsics file");
  std::string line, extra;
  if (!lines.next(&line))
    throw InputError(located(file, "line 1", "expected 'x y z roll pitch yaw', found an empty file"));
  if (lines.next(&extra))
    throw InputError(located(file, lines.where(), "expected one line 'x y z roll pitch yaw', found a second line"));
  std::vector<double> v;
  for (char& c : line) c = (c == '\t') ? ' ' : c;
  for (const std::string& token : detail::split(line, ' ')) {
    if (token.empty()) continue;  // repeated spaces
    double x = 0;
    if (!detail::parse_finite(token, &x)) {
      throw InputError(
          located(file, "line 1", "expected finite numbers 'x y z roll pitch yaw', found " + quote_input(token)));
    }
    v.push_back(x);
  }
  if (v.size() != 6) {
    throw InputError(
        located(file, "line 1", "expected 6 numbers 'x y z roll pitch yaw', found " + std::to_string(v.size())));
  }
  for (int i = 3; i < 6; ++i) {
    if (std::abs(v[i]) > 2.0 * M_PI)
      throw InputError(
          located(file, "line 1", "expected angles in radians within [-2π, 2π], found " + std::to_string(v[i])));
  }
  return se3_from_xyzrpy(v[0], v[1], v[2], v[3], v[4], v[5]);
}

Eigen::Isometry3d Extrinsics::T_ins_velo() const { return T_stereo_ins.inverse() * T_stereo_velo_left; }
Eigen::Isometry3d Extrinsics::T_radar_velo() const { return T_stereo_radar.inverse() * T_stereo_velo_left; }
Eigen::Isometry3d Extrinsics::T_ins_radar() const { return T_stereo_ins.inverse() * T_stereo_radar; }

Extrinsics sdk_extrinsics() {
  Extrinsics e;
  e.T_stereo_velo_left = se3_from_xyzrpy(-0.60072, -0.34077, -0.26837, -0.0053948, -0.041998, -3.1337);
  e.T_stereo_ins = se3_from_xyzrpy(-1.7132, 0.1181, 1.1948, -0.0125, 0.0400, 0.0050);
  e.T_stereo_radar = se3_from_xyzrpy(-0.71813, 0.12, -0.54479, 0, 0.05, 0);
  e.source = "built-in SDK values";
  return e;
}

Extrinsics read_extrinsics_dir(const std::string& dir) {
  if (!std::filesystem::is_directory(dir))
    throw InputError(located(dir, "", "expected an extrinsics folder, found none"));
  const std::filesystem::path d(dir);
  Extrinsics e;
  e.T_stereo_velo_left = read_extrinsics((d / "velodyne_left.txt").string());
  e.T_stereo_ins = read_extrinsics((d / "ins.txt").string());
  e.T_stereo_radar = read_extrinsics((d / "radar.txt").string());
  e.source = dir;
  return e;
}

Extrinsics load_extrinsics(const std::string& traversal_dir, const std::string& extrinsics_dir_or_empty) {
  if (!extrinsics_dir_or_empty.empty()) return read_extrinsics_dir(extrinsics_dir_or_empty);
  const std::filesystem::path own = std::filesystem::path(traversal_dir) / "extrinsics";
  if (std::filesystem::is_directory(own)) return read_extrinsics_dir(own.string());
  return sdk_extrinsics();
}

}  // namespace steadymap
