#pragma once
// bench_localization on a real traversal localised in a real map (--map): see
// bench_localization_real.cc.
#include "bench_localization_common.h"

namespace steadymap::bench {

/// Reads and deskews every scan once (not timed), then times NDT-MCL for each particle count and
/// PCL NDT scan-to-map tracking on the same scans, and prints the table. Returns the exit code.
/// Throws InputError on bad inputs (missing files, a map without georeference, no odometry).
int run_real_traversal(const Options& o);

}  // namespace steadymap::bench
