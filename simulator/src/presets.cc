#include "steadymap/simulator/presets.h"

#include "steadymap/formats/core/error.h"

namespace steadymap::sim {
namespace {

// Streets of English towns curve gently and meet at angles other than 90°: two waves on each axis,
// each sloping by up to 0.12 rad, 200–500 m long (curve radii down to ~130 m where two waves add;
// the demo and paper routes turn by 82–100° at their junctions, test
// Presets.StreetsCurveAndJunctionsMeetAtVariedAngles).
BendConfig town_bend() {
  BendConfig b;
  b.waves = 2;
  b.max_slope = 0.12;
  b.wavelength_min = 200.0;
  b.wavelength_max = 500.0;
  return b;
}

// Days of each preset: gaps between consecutive days (cycled) and whether the first and last day
// carry two traversals (mapping + localisation) as in the paper.
struct DayPattern {
  std::vector<int> gaps;
  bool two_on_ends;
  int default_days;
};

DayPattern pattern(const std::string& preset) {
  if (preset == "paper") return {{1, 1, 2, 1, 2, 1}, true, 7};
  if (preset == "demo") return {{2}, true, 3};
  return {{1}, false, 2};
}

TownConfig tiny_town() {
  TownConfig t;
  t.bend = town_bend();
  t.block_x = {40, 62, 40};
  t.block_y = {40, 42, 40};
  t.route = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
  t.parking_lot_blocks = {{1, 1}};
  t.sparse_streets = {{GridNode{1, 2}, GridNode{2, 2}}};
  t.kerbside_parking_share = 0.6;
  t.elevation.tilt_x = 0.004;
  return t;
}

TownConfig demo_town() {
  TownConfig t;
  t.bend = town_bend();
  t.block_x = {50, 60, 70, 50};
  t.block_y = {50, 72, 50};
  t.route = {{1, 1}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {1, 2}};
  t.parking_lot_blocks = {{2, 1}};
  t.park_blocks = {{3, 1}, {0, 0}};
  t.sparse_streets = {{GridNode{1, 2}, GridNode{2, 2}}};
  t.kerbside_parking_share = 0.6;
  t.elevation.tilt_y = -0.003;
  t.elevation.ramp_origin = {110.0, 0.0};
  t.elevation.ramp_length = 65.0;
  t.elevation.ramp_rise = 2.5;
  return t;
}

TownConfig paper_town() {
  TownConfig t;
  t.bend = town_bend();
  t.block_x = {60, 120, 100, 140, 140, 60};
  t.block_y = {60, 130, 140, 130, 60};
  t.route = {{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {5, 2}, {5, 3}, {5, 4},
             {4, 4}, {3, 4}, {2, 4}, {1, 4}, {1, 3}, {1, 2}};
  t.parking_lot_blocks = {{2, 1}, {4, 0}, {4, 3}};
  t.park_blocks = {{3, 2}, {5, 2}, {0, 4}};
  t.sparse_streets = {{GridNode{2, 4}, GridNode{4, 4}}, {GridNode{1, 2}, GridNode{1, 3}}};
  t.kerbside_parking_share = 0.55;
  t.elevation.tilt_x = 0.002;
  t.elevation.ramp_origin = {0.0, 200.0};
  t.elevation.ramp_heading = 1.5707963267948966;
  t.elevation.ramp_length = 130.0;
  t.elevation.ramp_rise = 5.0;
  return t;
}

}  // namespace

std::vector<std::string> preset_names() { return {"tiny", "demo", "paper", "test"}; }

SimulationConfig preset_config(const std::string& name) {
  SimulationConfig c;
  c.preset = name;
  if (name == "tiny" || name == "test") {
    c.town = tiny_town();
    c.lidar.firing_decimation = 3;
    c.ego.standing_start = 0.5;
    c.traffic.same_direction_spacing = 90;
    c.traffic.oncoming_spacing = 60;
    c.ego.overlap = 15.0;
    if (name == "test") {  // already moving at t = 0, 2.5 s per traversal
      c.ego.standing_start = -1e3;
      c.ego.max_duration = 2.5;
      c.lidar.firing_decimation = 1;
      c.traffic.warmup = 8.0;
    }
  } else if (name == "demo") {
    c.town = demo_town();
    c.raw_png = false;
    c.lidar.firing_decimation = 2;  // ~540 columns: 5 traversals fit in 2.5 GB and a minute
    c.traffic.light_share = 0.3;
    c.traffic.lateral_accel = 2.8;
  } else if (name == "paper") {
    c.town = paper_town();
  } else {
    throw InputError(located("--preset", "", "expected tiny, demo, paper or test, found " + quote_input(name)));
  }
  set_days(&c, pattern(name).default_days);
  return c;
}

void set_days(SimulationConfig* c, int days) {
  const DayPattern p = pattern(c->preset);
  if (days < (p.two_on_ends ? 2 : 1)) {
    throw InputError(located("--days", "", std::string("expected at least ") + (p.two_on_ends ? "2" : "1") +
                                               " days for preset " + c->preset + ", found " + std::to_string(days)));
  }
  c->schedule.clear();
  int day = 0;
  for (int k = 0; k < days; ++k) {
    const bool end = k == 0 || k == days - 1;
    c->schedule.push_back({day, end && (p.two_on_ends || k == 0)});
    if (end && p.two_on_ends) c->schedule.push_back({day, false});
    day += p.gaps[static_cast<std::size_t>(k) % p.gaps.size()];
  }
}

}  // namespace steadymap::sim
