#include "steadymap/partition/ground_segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steadymap {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kTwoPi = 6.283185307179586;

struct Bin {
  float lowest_up = std::numeric_limits<float>::infinity();  // height (up) of the bin's lowest point
  float highest_up = -std::numeric_limits<float>::infinity();
  float range = 0.0f;
};

/// The horizontal range of a point: hypotf's value (glibc computes it as this double expression,
/// rounded once to float), without its call.
float horizontal_range(float x, float y) {
  return static_cast<float>(std::sqrt(static_cast<double>(x) * x + static_cast<double>(y) * y));
}

/// The sector of bearing atan2(y, x) (as float, like std::atan2 of floats) among `sectors` from −π:
/// an odd polynomial for atan on [0, 1] (Abramowitz & Stegun 4.4.49, |error| ≤ 1e-5 rad) decides,
/// unless the bearing lies within 4e-5 rad of a sector boundary, where atan2f itself does: the
/// same sector as atan2f for every point, at a fraction of its cost.
int sector_of(float x, float y, double sector_scale, int sectors) {
  constexpr double kHalfPi = 1.5707963267948966, kPi = 3.141592653589793;
  const double ax = std::abs(static_cast<double>(x)), ay = std::abs(static_cast<double>(y));
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  double u = -1.0;
  if (hi > 0.0 && std::isfinite(hi)) {
    const double t = lo / hi, t2 = t * t;
    double a = t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
    if (ay > ax) a = kHalfPi - a;
    if (x < 0.0f) a = kPi - a;
    if (y < 0.0f) a = -a;
    u = (a + kPi) * sector_scale;
  }
  const double margin = 4e-5 * sector_scale;
  const double frac = u - static_cast<double>(static_cast<int>(u));  // u ≥ 0: the cast is floor
  if (!(u >= 0.0) || frac < margin || frac > 1.0 - margin) u = (std::atan2(y, x) + kPi) * sector_scale;
  return std::min(std::max(static_cast<int>(u), 0), sectors - 1);
}

/// Ground height (up) per bin of one sector, from its bins' lowest points (see header). anchors:
/// scratch.
void sector_ground_line(const Bin* bins, int n_bins, const GroundConfig& c, float* ground_up, std::vector<int>* anchor_scratch) {
  const double prior = -c.sensor_height;
  double last_r = 0.0, last_h = prior;
  bool have = false;
  std::vector<int>& anchors = *anchor_scratch;
  anchors.clear();
  for (int b = 0; b < n_bins; ++b) {
    if (!std::isfinite(bins[b].lowest_up) || bins[b].highest_up - bins[b].lowest_up > c.max_bin_span) continue;
    const double r = bins[b].range, h = bins[b].lowest_up;
    const double allowed = have ? c.step_tolerance + c.max_slope * (r - last_r) : c.prior_tolerance + c.prior_slope * r;
    if (std::abs(h - last_h) <= allowed) {
      anchors.push_back(b);
      last_r = r, last_h = h, have = true;
    }
  }
  // Interpolate between anchors (flat after the last; the prior without any). Before the first,
  // from the prior under the sensor: a far first anchor (the near ground hidden by a vehicle
  // following close) must not lift the ground line over that vehicle.
  if (anchors.empty()) {
    for (int b = 0; b < n_bins; ++b) ground_up[b] = static_cast<float>(prior);
    return;
  }
  const Bin& first = bins[anchors.front()];
  for (int b = 0; b < anchors.front(); ++b) {
    const double f = std::clamp((b + 0.5) * c.bin_length / std::max(1e-6, double(first.range)), 0.0, 1.0);
    ground_up[b] = static_cast<float>(prior + f * (first.lowest_up - prior));
  }
  std::size_t a = 0;
  for (int b = anchors.front(); b < n_bins; ++b) {
    while (a + 1 < anchors.size() && anchors[a + 1] <= b) ++a;
    const Bin& lo = bins[anchors[a]];
    if (b <= anchors[a] || a + 1 == anchors.size()) {
      ground_up[b] = lo.lowest_up;
      continue;
    }
    const Bin& hi = bins[anchors[a + 1]];
    const double r_mid = (b + 0.5) * c.bin_length;
    const double f = std::clamp((r_mid - lo.range) / std::max(1e-6, double(hi.range - lo.range)), 0.0, 1.0);
    ground_up[b] = static_cast<float>(lo.lowest_up + f * (hi.lowest_up - lo.lowest_up));
  }
}

}  // namespace

std::string GroundConfig::validate() const {
  if (sectors < 8 || sectors > 4096) return "ground.sectors must be in [8, 4096]";
  if (!(bin_length > 0.0)) return "ground.bin_length must be > 0";
  if (!(max_range > bin_length)) return "ground.max_range must be > ground.bin_length";
  if (!(sensor_height > 0.0)) return "ground.sensor_height must be > 0";
  if (!(prior_tolerance > 0.0)) return "ground.prior_tolerance must be > 0";
  if (!(prior_slope >= 0.0)) return "ground.prior_slope must be >= 0";
  if (!(max_bin_span > 0.0)) return "ground.max_bin_span must be > 0";
  if (!(max_slope >= 0.0)) return "ground.max_slope must be >= 0";
  if (!(step_tolerance >= 0.0)) return "ground.step_tolerance must be >= 0";
  if (!(ground_threshold > 0.0)) return "ground.ground_threshold must be > 0";
  return "";
}

void level_points(const std::vector<Eigen::Vector3f>& p_sensor, const Eigen::Isometry3d& T_world_sensor,
                  std::vector<Eigen::Vector3f>* p_level) {
  const Eigen::Matrix3f R = T_world_sensor.linear().cast<float>();
  p_level->resize(p_sensor.size());
  for (std::size_t i = 0; i < p_sensor.size(); ++i) (*p_level)[i] = R * p_sensor[i];
}

void segment_ground(const std::vector<Eigen::Vector3f>& p_level, const GroundConfig& c, GroundResult* out) {
  const int n_bins = static_cast<int>(std::ceil(c.max_range / c.bin_length));
  const std::size_t n = p_level.size();
  std::vector<Bin> bins(static_cast<std::size_t>(c.sectors) * n_bins);
  std::vector<std::int32_t> cell(n, -1);
  const double sector_scale = c.sectors / kTwoPi;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = p_level[i];
    const double r = horizontal_range(p.x(), p.y());
    if (!(r < c.max_range)) continue;
    const int s = sector_of(p.x(), p.y(), sector_scale, c.sectors);
    const int b = std::min(static_cast<int>(r / c.bin_length), n_bins - 1);
    const std::int32_t k = s * n_bins + b;
    cell[i] = k;
    const float up = -p.z();
    Bin& bin = bins[k];
    if (up < bin.lowest_up) {
      bin.lowest_up = up;
      bin.range = static_cast<float>(r);
    }
    bin.highest_up = std::max(bin.highest_up, up);
  }
  std::vector<float> ground_up(bins.size());
  std::vector<int> anchors;
  anchors.reserve(static_cast<std::size_t>(n_bins));
  for (int s = 0; s < c.sectors; ++s) sector_ground_line(&bins[s * n_bins], n_bins, c, &ground_up[s * n_bins], &anchors);
  out->height_above_ground.assign(n, kNaN);
  out->is_ground.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (cell[i] < 0) continue;
    const float hag = -p_level[i].z() - ground_up[cell[i]];
    out->height_above_ground[i] = hag;
    out->is_ground[i] = hag < c.ground_threshold ? 1 : 0;
  }
}

}  // namespace steadymap
