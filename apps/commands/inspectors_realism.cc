// steadymap realism: how close simulated scans are to real ones (range histogram, cell shapes, the
// along-track information kept by static points), per data set and as JS divergences.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "number_checks.h"
#include "progress.h"
#include "steadymap/inspectors/realism_report.h"

namespace steadymap::cli {

void add_realism_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("realism", "Compare simulated scans with real ones: range and cell-shape histograms (JS divergence, bits), "
                                            "along-track information kept by static points");
  struct Args {
    RealismOptions o;
    std::string json;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  reads_folder(cmd->add_option("--real", a->o.real_dirs, "Real data set: a RobotCar traversal folder or SemanticKITTI scans (repeatable)"));
  reads_folder(cmd->add_option("--sim", a->o.sim_dirs, "Simulated traversal folder; classes from its truth/ (repeatable)"));
  reads_folder(cmd->add_option("--real-gt", a->o.gt_real_dirs,
                               "Real ground truth alone: a folder with gt/radar_odometry.csv, scans not needed (repeatable)"));
  reads_folder(cmd->add_option("--sim-gt", a->o.gt_sim_dirs,
                               "Simulated traversal whose ground truth alone is compared with its truth/ (repeatable)"));
  checked(cmd->add_option("--every", a->o.sim_every, "Use every Nth scan of a simulated set"), {1, 1e9, "", false, true})->capture_default_str();
  checked(cmd->add_option("--every-real", a->o.real_every, "Use every Nth scan of a real set"), {1, 1e9, "", false, true})->capture_default_str();
  checked(cmd->add_option("--max-scans", a->o.max_scans, "At most M scans per set after the stride (0 = all)"), {0, 1e12, "", false, true});
  checked(cmd->add_option("--threads", a->o.threads, "Scans processed at once (default: all cores; the output does not depend on it)"),
          {1, 256, "", false, true});
  writes(cmd->add_option("--json", a->json, "Also write the numbers (with per-scan values and the histograms) as JSON"));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress display");
  cmd->callback([a] {
    std::shared_ptr<Progress> display;
    if (!a->quiet) display = std::make_shared<Progress>("realism", "scans", false);
    const RealismReport r = realism_report(a->o, [display](std::size_t done, std::size_t total) {
      if (display) display->update(done, total);
    });
    std::printf("%s", realism_to_text(r).c_str());
    if (!a->json.empty()) write_realism_json(a->json, r);
  });
}

}  // namespace steadymap::cli
