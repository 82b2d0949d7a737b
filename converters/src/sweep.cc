#include "steadymap/converters/sweep.h"

#include <algorithm>
#include <cmath>

namespace steadymap {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

void SweepTiming::compute(const VelodyneScan& scan, double scan_period_s) {
  const std::size_t n = scan.size();
  period_us_ = static_cast<Timestamp>(std::llround(scan_period_s * 1e6));
  index_.resize(n);
  double first_azimuth[32] = {0.0};
  bool seen[32] = {false};
  const bool stamped = scan.point_stamps_us.size() == n;
  const bool ringed = scan.ring.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    double f = 0.0;
    if (stamped) {
      f = static_cast<double>(scan.point_stamps_us[i] - scan.stamp_us) / static_cast<double>(period_us_);
    } else {
      const Eigen::Vector3f& p = scan.points_sensor[i];
      const int r = ringed ? scan.ring[i] % 32 : 0;
      const double az = std::atan2(p.y(), p.x());
      if (!seen[r]) {
        first_azimuth[r] = az;
        seen[r] = true;
      }
      f = std::fmod(az - first_azimuth[r] + 2 * kTwoPi, kTwoPi) / kTwoPi;
    }
    index_[i] = static_cast<std::uint8_t>(std::clamp(static_cast<int>(std::lround(f * (kSweepPoses - 1))), 0, kSweepPoses - 1));
  }
}

Timestamp SweepTiming::pose_stamp(Timestamp scan_stamp_us, int k) const {
  return scan_stamp_us + period_us_ * k / (kSweepPoses - 1);
}

namespace {

template <typename Scalar>
void deskew_in(const VelodyneScan& scan, const SweepTiming& timing,
               const std::function<Eigen::Isometry3d(Timestamp)>& T_ref_sensor_at,
               std::vector<Eigen::Matrix<Scalar, 3, 1>>* points_ref) {
  std::array<Eigen::Transform<Scalar, 3, Eigen::Isometry>, SweepTiming::kSweepPoses> poses;
  for (int k = 0; k < SweepTiming::kSweepPoses; ++k) {
    poses[k] = T_ref_sensor_at(timing.pose_stamp(scan.stamp_us, k)).template cast<Scalar>();
  }
  points_ref->resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    (*points_ref)[i] = poses[timing.pose_of(i)] * scan.points_sensor[i].template cast<Scalar>();
  }
}

}  // namespace

void deskew_sweep(const VelodyneScan& scan, const SweepTiming& timing,
                  const std::function<Eigen::Isometry3d(Timestamp)>& T_ref_sensor_at, std::vector<Eigen::Vector3f>* points_ref) {
  deskew_in(scan, timing, T_ref_sensor_at, points_ref);
}

void deskew_sweep(const VelodyneScan& scan, const SweepTiming& timing,
                  const std::function<Eigen::Isometry3d(Timestamp)>& T_ref_sensor_at, std::vector<Eigen::Vector3d>* points_ref) {
  deskew_in(scan, timing, T_ref_sensor_at, points_ref);
}

}  // namespace steadymap
