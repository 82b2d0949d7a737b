#include <iostream>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "inspectors_isolate.h"
#include "steadymap/inspectors/exporters.h"

namespace steadymap::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Write a map as PCD / PLY (cell means), OctoMap .bt or beluga's NDT HDF5");
  struct Args {
    std::string map, out, format, cells = "points", frame = "frd";
    double sigma = 2.0;
  };
  auto args = std::make_shared<Args>();
  reads(cmd->add_option("map", args->map, "Map archive (.h5)"))->required();
  cmd->add_option("--format", args->format, "pcd | ply | bt | ot (OctoMap with log-odds) | beluga | ellipsoids (PLY mesh of the NDT Gaussians); the output's extension must agree (.pcd, .ply, .bt, .ot, .h5, .ply)")->required();
  writes(cmd->add_option("-o,--output", args->out, "Output file"))->required();
  cmd->add_option("--cells", args->cells,
                  "pcd / ply: which cells become points: 'points' (n > 0), 'occupied' (log-odds > 0) or 'all'")
      ->capture_default_str();
  cmd->add_option("--sigma", args->sigma, "ellipsoids: size in standard deviations")->capture_default_str();
  cmd->add_option("--frame", args->frame,
                  "frd (the archive's: x forward, y right, z down) or flu (x forward, y left, z up: ROS REP-103)")
      ->capture_default_str();
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([args, isolate] {
    const ExportFormat format = parse_export_format(args->format);
    const CellSelection cells = parse_cell_selection(args->cells);
    const MapFrame frame = parse_map_frame(args->frame, "--frame");
    run_maybe_isolated(*isolate, {args->map}, [&] {
      const ExportStats stats = export_map(args->map, args->out, format, cells, frame, args->sigma);
      std::cout << export_stats_to_text(stats, to_string(format), args->out);
    });
  });
}

}  // namespace steadymap::cli
