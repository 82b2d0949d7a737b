#include "steadymap/inspectors/realism_gt.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "steadymap/converters/extrinsics.h"
#include "steadymap/formats/io/tum.h"

namespace steadymap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double lag1_autocorrelation(const std::vector<double>& r) {
  if (r.size() < 3) return kNaN;
  double mean = 0;
  for (double v : r) mean += v;
  mean /= static_cast<double>(r.size());
  double num = 0, den = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    den += (r[i] - mean) * (r[i] - mean);
    if (i + 1 < r.size()) num += (r[i] - mean) * (r[i + 1] - mean);
  }
  return den > 0 ? num / den : kNaN;
}

/// Residuals of v about its centred moving mean of `window` values (the ends, where the window does
/// not fit, are left out).
std::vector<double> moving_mean_residuals(const std::vector<double>& v, int window) {
  std::vector<double> out;
  const std::size_t w = static_cast<std::size_t>(window), h = w / 2;
  for (std::size_t i = h; i + h < v.size(); ++i) {
    double sum = 0;
    for (std::size_t k = i - h; k <= i + h; ++k) sum += v[k];
    out.push_back(v[i] - sum / static_cast<double>(w));
  }
  return out;
}

/// Over the rows i − 1, i, i + 1 that all move (moving[i]).
double second_difference_sigma(const std::vector<double>& v, const std::vector<bool>& moving) {
  std::vector<double> d;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (moving[i - 1] && moving[i] && moving[i + 1]) d.push_back(v[i + 1] - 2.0 * v[i] + v[i - 1]);
  }
  return robust_sigma(d) / std::sqrt(6.0);
}

/// Best rigid 2-D fit of `a` onto `b` (least squares, no scale): RMSE and maximum of the residuals.
void rigid_fit_errors(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double* rmse, double* max) {
  Eigen::Vector2d ma = Eigen::Vector2d::Zero(), mb = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double sxx = 0, sxy = 0;  // the rotation that maximises Σ (b − mb) · R (a − ma)
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d p = a[i] - ma, q = b[i] - mb;
    sxx += p.dot(q);
    sxy += p.x() * q.y() - p.y() * q.x();
  }
  const double th = std::atan2(sxy, sxx);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(th).toRotationMatrix();
  double sum = 0;
  *max = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double e = (R * (a[i] - ma) + mb - b[i]).norm();
    sum += e * e;
    *max = std::max(*max, e);
  }
  *rmse = std::sqrt(sum / static_cast<double>(a.size()));
}

Eigen::Vector2d xy(const Eigen::Isometry3d& T) { return T.translation().head<2>(); }

void add_truth_statistics(const Trajectory& chained, const Trajectory& truth, const GroundTruthRealismConfig& c,
                          GroundTruthRealism* g) {
  std::vector<Eigen::Vector2d> est, ref;
  Eigen::Isometry3d T_world_G = Eigen::Isometry3d::Identity(), T_last_true = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_last_chained = Eigen::Isometry3d::Identity();
  for (const StampedPose& p : chained.poses()) {
    Eigen::Isometry3d T_true;
    if (!truth.at(p.stamp_us, &T_true)) continue;
    const Eigen::Isometry3d T_planar = to_isometry(to_pose2(T_true));
    if (est.empty()) T_world_G = T_planar * p.T_world_body.inverse();
    est.push_back(xy(p.T_world_body));
    ref.push_back(xy(T_planar));
    T_last_true = T_planar;
    T_last_chained = p.T_world_body;
  }
  g->truth_poses = est.size();
  if (est.size() < 2) return;
  g->has_truth = true;
  g->drift_m = (xy(T_world_G * T_last_chained) - xy(T_last_true)).norm();
  g->drift_per_km = g->length_m > 0 ? g->drift_m / (g->length_m / 1000.0) : kNaN;
  rigid_fit_errors(est, ref, &g->aligned_rmse_m, &g->aligned_max_m);
  double true_length = 0;
  for (std::size_t i = 1; i < ref.size(); ++i) true_length += (ref[i] - ref[i - 1]).norm();
  g->closes = (ref.back() - ref.front()).norm() < c.closes_fraction * true_length;
}

}  // namespace

GroundTruthRealism::GroundTruthRealism()
    : closure_m(kNaN), closure_per_km(kNaN), drift_m(kNaN), drift_per_km(kNaN), aligned_rmse_m(kNaN), aligned_max_m(kNaN),
      jitter(Eigen::Vector3d::Constant(kNaN)), jitter_ac1(Eigen::Vector3d::Constant(kNaN)), jitter_hf(Eigen::Vector3d::Constant(kNaN)) {}

std::string GroundTruthRealismConfig::validate() const {
  if (window < 3 || window % 2 == 0 || window > 1001) return "window: expected an odd number of rows in 3…1001";
  if (!(closes_fraction > 0 && closes_fraction < 1)) return "closes_fraction: expected a value in (0, 1)";
  if (!(moving_row >= 0) || !std::isfinite(moving_row)) return "moving_row: expected a finite value ≥ 0 m";
  return "";
}

double robust_sigma(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  const double m = median_of(values);
  for (double& v : values) v = std::abs(v - m);
  return 1.4826 * median_of(values);
}

GroundTruthRealism ground_truth_realism(const std::vector<RadarOdometryRecord>& rows, const Trajectory& truth,
                                        const GroundTruthRealismConfig& c) {
  if (std::string e = c.validate(); !e.empty()) throw std::invalid_argument("ground_truth_realism: " + e);
  GroundTruthRealism g;
  g.rows = rows.size();
  const Trajectory chained = chain_radar_odometry(rows);
  const std::vector<StampedPose>& poses = chained.poses();
  for (std::size_t i = 1; i < poses.size(); ++i) g.length_m += (xy(poses[i].T_world_body) - xy(poses[i - 1].T_world_body)).norm();
  g.end_to_start_m = (xy(poses.back().T_world_body) - xy(poses.front().T_world_body)).norm();
  std::vector<double> comp[3];
  std::vector<bool> moving;
  for (const RadarOdometryRecord& r : rows) {
    comp[0].push_back(r.x), comp[1].push_back(r.y), comp[2].push_back(r.yaw);
    moving.push_back(r.x >= c.moving_row);
  }
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> res = moving_mean_residuals(comp[k], c.window);
    g.jitter[k] = robust_sigma(res);
    g.jitter_ac1[k] = lag1_autocorrelation(res);
    g.jitter_hf[k] = second_difference_sigma(comp[k], moving);
  }
  if (!truth.empty()) add_truth_statistics(chained, truth, c, &g);
  if (!g.has_truth) g.closes = g.length_m > 0 && g.end_to_start_m < c.closes_fraction * g.length_m;
  if (g.closes) {
    g.closure_m = g.end_to_start_m;
    g.closure_per_km = g.length_m > 0 ? g.closure_m / (g.length_m / 1000.0) : kNaN;
  }
  return g;
}

Trajectory read_truth_radar_poses(const std::string& traversal_dir) {
  const std::string path = traversal_dir + "/truth/poses_velodyne.tum";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {};
  const Trajectory velo = read_tum(path);
  const Eigen::Isometry3d T_velo_radar = load_extrinsics(traversal_dir, "").T_radar_velo().inverse();
  std::vector<StampedPose> poses;
  poses.reserve(velo.size());
  for (const StampedPose& p : velo.poses()) poses.push_back({p.stamp_us, p.T_world_body * T_velo_radar});
  return Trajectory(std::move(poses), path);
}

}  // namespace steadymap
