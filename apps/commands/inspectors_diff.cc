#include <iostream>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "inspectors_isolate.h"
#include "number_checks.h"
#include "steadymap/inspectors/diff.h"
#include "steadymap/inspectors/exporters.h"

namespace steadymap::cli {
namespace {

struct Args {
  std::string a, b, points;
  bool json = false;
  DiffConfig config;
};

void run_diff(const Args& args) {
  std::unique_ptr<PointSink> sink;
  if (!args.points.empty()) sink = make_point_sink(args.points, diff_point_fields());
  const DiffResult r = diff_archives(args.a, args.b, args.config, sink.get());
  for (const std::string& w : r.warnings) std::cerr << "steadymap diff: warning: " << w << "\n";
  std::cout << (args.json ? diff_to_json(r) + "\n" : diff_to_text(r)) << std::flush;
  if (!r.identical()) throw ExitCode{1};
}

}  // namespace

// Exit status like diff(1): 0 the maps are identical, 1 they differ, 2 error (bad or incomparable input).
void add_diff_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "diff", "Compare two maps of the same place cell by cell (exit 0 identical, 1 different, 2 error)");
  auto args = std::make_shared<Args>();
  reads(cmd->add_option("a", args->a, "Reference map A (.h5), e.g. the baseline map"))->required();
  reads(cmd->add_option("b", args->b, "Other map B (.h5), e.g. the static map or another day's map"))->required();
  cmd->add_flag("--json", args->json, "Print JSON instead of text");
  writes(cmd->add_option("-o,--output", args->points, "Also write the differing cells as points (.ply or .pcd), coloured by kind"));
  checked(cmd->add_option("--origin-tolerance", args->config.origin_tolerance_m, "Georeference origins closer than this are the same [m]"), {0, 1e6, "m"})
      ->capture_default_str();
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([args, isolate] { run_maybe_isolated(*isolate, {args->a, args->b}, [&] { run_diff(*args); }); });
}

}  // namespace steadymap::cli
