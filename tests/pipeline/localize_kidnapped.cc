// The kidnapped vehicle, a robustness experiment of `steadymap localize` that users never run:
// method combined from a Gaussian start, and at scan K the vehicle is carried S scans ahead while
// the odometry reports one ordinary step (run_localize's Kidnapping). Writes the estimates (TUM)
// and the per-scan log (CSV, as localize --log) and prints the summary line the test reads.
//
//   localize_kidnapped MAP TRAVERSAL REFERENCE K S SEED OUT.tum LOG.csv
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "steadymap/pipeline/localize_job.h"

int main(int argc, char** argv) {
  if (argc != 9) {
    std::fprintf(stderr, "usage: localize_kidnapped MAP TRAVERSAL REFERENCE K S SEED OUT.tum LOG.csv\n");
    return 2;
  }
  try {
    steadymap::LocalizeOptions o;
    o.map = argv[1];
    o.traversal = argv[2];
    o.reference = argv[3];
    o.method = steadymap::LocalizeMethod::kCombined;
    o.init = steadymap::LocalizeInit::kGaussian;
    o.seed = std::stoull(argv[6]);
    o.seed_given = true;
    o.output = argv[7];
    o.log = argv[8];
    const steadymap::Kidnapping kidnapping{std::stoull(argv[4]), std::stoull(argv[5])};
    const steadymap::LocalizeSummary s = steadymap::run_localize(o, {}, kidnapping);
    // Known answers of any kidnapped run: the estimates were written, one per scan fed (the kidnapping's
    // scans left out), every scan counted under one status.
    if (!s.written || s.scans == 0 || s.tracking + s.lost + s.initializing != s.scans) {
      std::fprintf(stderr, "localize_kidnapped: assertion failed: written %d, %llu scans, statuses %llu\n", s.written ? 1 : 0,
                   static_cast<unsigned long long>(s.scans), static_cast<unsigned long long>(s.tracking + s.lost + s.initializing));
      return 1;
    }
    std::printf("%llu poses; lost %llu (%llu episodes); final status %s\n", static_cast<unsigned long long>(s.scans),
                static_cast<unsigned long long>(s.lost), static_cast<unsigned long long>(s.lost_episodes), s.final_status.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "localize_kidnapped: %s\n", e.what());
    return 1;
  }
}
