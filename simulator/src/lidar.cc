#include "steadymap/simulator/lidar.h"

#include <cmath>

#include "steadymap/simulator/robotcar.h"

namespace steadymap::sim {

Timestamp ScanTiming::column_stamp(int c) const { return std::llround(first_us + c * column_period_us); }

std::uint16_t ScanTiming::column_azimuth_raw(int c) const {
  double a = std::fmod(azimuth_start + c * azimuth_step, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return static_cast<std::uint16_t>(std::llround(a / (2.0 * M_PI) * kHdl32AzimuthUnits) % kHdl32AzimuthUnits);
}

std::vector<ScanTiming> scan_timings(const LidarConfig& c, double t_begin_us, double t_end_us, Rng& rng) {
  std::vector<ScanTiming> out;
  double t = t_begin_us;
  double drift = 0.0;  // slow wander of the spin rate
  for (;;) {
    drift = 0.95 * drift + rng.normal(0.0, c.firings_jitter * 0.3);
    const int firings = static_cast<int>(std::lround(c.firings_per_turn + drift + rng.normal(0.0, 0.5)));
    const double period = firings * c.firing_period_us;
    if (t + period > t_end_us) break;
    ScanTiming s;
    s.first_us = t;
    s.stamp_us = std::llround(t);
    s.columns = firings / c.firing_decimation;
    s.column_period_us = c.firing_period_us * c.firing_decimation;
    s.azimuth_step = 2.0 * M_PI * c.firing_decimation / firings;
    s.azimuth_start = c.start_azimuth + rng.uniform(0.0, 2.0 * M_PI / firings);
    out.push_back(s);
    t += period;
  }
  return out;
}

std::size_t SimScan::valid_count() const {
  std::size_t n = 0;
  for (const SimReturn& r : returns) n += r.range_raw != 0;
  return n;
}

}  // namespace steadymap::sim
