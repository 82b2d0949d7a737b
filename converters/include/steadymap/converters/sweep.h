#pragma once
// Motion compensation of one Velodyne sweep: every point is moved from the sensor frame at its
// own time into one reference frame. A scan is not motion compensated on disk (CONVENTIONS §1: each
// column was taken from the pose at its own stamp), and at 10 m/s or 0.5 rad/s the sweep's 50 ms
// shift points by 0.5 m / 1.5 m at 60 m, more than the 0.6 m cells the map and the localiser use.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "steadymap/converters/velodyne.h"

namespace steadymap {

/// A point's time within its sweep, quantised to kSweepPoses poses (≤ 1.6 ms apart at 20 Hz).
class SweepTiming {
 public:
  static constexpr int kSweepPoses = 32;

  /// The time of each point: its own column stamp (.png), else its azimuth within the sweep
  /// measured from the first point of its ring (rings are stored in azimuth order from the sweep
  /// start, as in the .bin files). scan_period_s: sweep duration (HDL-32E at 20 Hz: 0.05 s).
  void compute(const VelodyneScan& scan, double scan_period_s);

  /// Stamp of pose k of the sweep [µs].
  Timestamp pose_stamp(Timestamp scan_stamp_us, int k) const;
  /// Index of point i's pose in [0, kSweepPoses).
  int pose_of(std::size_t i) const { return index_[i]; }
  std::size_t size() const { return index_.size(); }

 private:
  Timestamp period_us_ = 50000;
  std::vector<std::uint8_t> index_;
};

/// Points of `scan` in the frame R: p_R = T_R_sensor(t_i) · p_sensor_i, where T_R_sensor(t) is
/// given at the kSweepPoses stamps of `timing` by `T_ref_sensor_at(stamp_us)`. In single
/// precision (poses cast to float): points near the sensor, e.g. the mid-sweep sensor frame.
void deskew_sweep(const VelodyneScan& scan, const SweepTiming& timing,
                  const std::function<Eigen::Isometry3d(Timestamp)>& T_ref_sensor_at, std::vector<Eigen::Vector3f>* points_ref);
/// The same in double precision (poses and points): points far from R's origin, e.g. in the world.
void deskew_sweep(const VelodyneScan& scan, const SweepTiming& timing,
                  const std::function<Eigen::Isometry3d(Timestamp)>& T_ref_sensor_at, std::vector<Eigen::Vector3d>* points_ref);

}  // namespace steadymap
