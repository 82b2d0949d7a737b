#pragma once
// Named data sets:
//   tiny  — a ~200 m loop round one block with a parking lot, 2 days (one traversal each), the
//           Velodyne at a third of its azimuth resolution (every 3rd firing, ~7.5 k points), raw
//           .png on; for end-to-end tests.
//   demo  — a ~400 m loop round two blocks, a parking lot, parks, a sparse street and a ramp;
//           3 days over 5 (days 0, 2, 4; two traversals on the first and last), the Velodyne at
//           half its azimuth resolution (~540 columns, ~11 k points), raw .png off; the README's
//           main job (5 traversals in < 2.5 GB).
//   paper — a ~1.8 km loop through a town of 30 blocks, 7 days over 9 (0 1 2 4 5 7 8; two
//           traversals on the first and last day: 9 traversals), full resolution, raw .png on.
//   test  — the tiny town, two traversals of 2.5 s each: for unit tests.
#include <string>
#include <vector>

#include "steadymap/simulator/config.h"

namespace steadymap::sim {

std::vector<std::string> preset_names();
/// The config of a preset; throws InputError for an unknown name.
SimulationConfig preset_config(const std::string& name);
/// Replaces the schedule by one of `days` days with the preset's pattern (day gaps; mapping
/// traversals first on the first and last day). Throws InputError for days < 1 (2 for presets
/// with mapping on the last day).
void set_days(SimulationConfig* config, int days);

}  // namespace steadymap::sim
