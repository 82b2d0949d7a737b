#pragma once
// The simulated Velodyne HDL-32E: firing schedule, returns and one scan's raw content. A scan is
// one revolution; its stamp is the time of its first column. Columns are not motion compensated:
// each is cast from the vehicle pose at its own time stamp.
#include <cstdint>
#include <vector>

#include "steadymap/formats/core/pose.h"
#include "steadymap/simulator/rng.h"

namespace steadymap::sim {

struct LidarConfig {
  double firing_period_us = 46.08;      ///< µs between firings of the 32 lasers (12 per 552.96 µs packet)
  int firing_decimation = 1;            ///< keep every n-th firing: 1 = the real ~1,085 columns per turn at 20 Hz
  double firings_per_turn = 1085.0;     ///< nominal firings per revolution (20 Hz)
  double firings_jitter = 3.0;          ///< firings (1σ) by which a revolution varies
  double start_azimuth = 3.21;          ///< rad, raw azimuth where a revolution (a scan) begins
  double range_noise = 0.02;            ///< m (1σ) on every range
  double max_range = 100.0;             ///< m, no return beyond
  double min_range = 1.0;               ///< m, returns at or below are dropped (as in the SDK's .bin)
  double dropout = 0.01;                ///< probability of a missing return anywhere
  double far_dropout = 0.5;             ///< extra miss probability at max range on dark surfaces (∝ (r/max)²)
  double intensity_noise = 1.5;         ///< raw intensity units (1σ)
};

/// When a scan is taken and how its columns are laid out.
struct ScanTiming {
  Timestamp stamp_us = 0;       ///< first column
  int columns = 0;              ///< columns written (after decimation)
  double first_us = 0.0;        ///< µs, exact time of the first column
  double column_period_us = 0;  ///< µs between written columns
  double azimuth_start = 0.0;   ///< rad, of the first column
  double azimuth_step = 0.0;    ///< rad between written columns
  Timestamp column_stamp(int c) const;
  /// Raw azimuth (0.01°) of column c.
  std::uint16_t column_azimuth_raw(int c) const;
};

/// The revolutions that fit in [t_begin_us, t_end_us], continuous like a spinning sensor.
std::vector<ScanTiming> scan_timings(const LidarConfig& config, double t_begin_us, double t_end_us, Rng& rng);

/// One laser return with what the simulator knows about it.
struct SimReturn {
  std::uint16_t range_raw = 0;   ///< × 2 mm; 0 = no return
  std::uint8_t intensity = 0;
  std::uint8_t dynamic = 0;      ///< true DynamicClass
  std::uint16_t semantic = 0;    ///< true SemanticKITTI id
  std::uint8_t vehicle_edge = 0; ///< 1 when on a vehicle within LabelNoiseConfig::edge_width of a box edge
  std::uint32_t object = 0;      ///< object id (0 = ground)
};

/// A scan as the sensor saw it: laser-major returns, returns[k · columns + c].
struct SimScan {
  ScanTiming timing;
  std::vector<std::uint16_t> azimuth_raw;
  std::vector<Timestamp> column_stamps;
  std::vector<SimReturn> returns;
  const SimReturn& at(int laser, int column) const {
    return returns[static_cast<std::size_t>(laser) * static_cast<std::size_t>(timing.columns) + static_cast<std::size_t>(column)];
  }
  /// Number of returns that the .bin keeps (range > min range).
  std::size_t valid_count() const;
};

}  // namespace steadymap::sim
