#include <cmath>
#include <iostream>
#include <memory>

#include "commands.h"
#include "output_roles.h"
#include "inspectors_isolate.h"
#include "number_checks.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/render.h"

namespace steadymap::cli {
namespace {

struct Args {
  std::string map, png, color = "class";
  RenderConfig config;
};

void draw(const Args& args) {
  const RenderResult r = render_map(args.map, args.png, args.config);
  std::cout << "render: " << r.width << " x " << r.height << " px at " << r.resolution << " m/px, " << r.cells_drawn
            << " cells drawn";
  if (!args.config.diff_map.empty()) std::cout << ", " << r.diff_cells_drawn << " cells only in " << args.config.diff_map;
  std::cout << " -> " << args.png << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Draw a map from above as a PNG (class or occupancy colours, scale bar, georeference)");
  auto args = std::make_shared<Args>();
  reads(cmd->add_option("map", args->map, "Map archive (.h5)"))->required();
  writes(cmd->add_option("-o,--output", args->png, "Output PNG"))->required();
  cmd->add_option("--color", args->color, "Colour cells by 'class' (dominant dynamic class) or 'occupancy'")->capture_default_str();
  cmd->add_option("--resolution", args->config.resolution, "Metres per pixel (0: longer side ~1600 px)")->capture_default_str();
  reads(cmd->add_option("--trajectory", args->config.trajectories, "TUM trajectory to draw over the map (repeatable)"));
  reads(cmd->add_option("--diff", args->config.diff_map, "Second map: its occupied cells that MAP lacks are drawn red"));
  cmd->add_option("--title", args->config.title, "Caption title (default: the map's file name)");
  checked(cmd->add_option("--max-pixels", args->config.max_pixels, "Refuse larger pictures (limit: 2^28, 16384 x 16384 px)"), {1, 268435456, "px", false, true})->capture_default_str();
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([args, isolate] {
    if (!(args->config.resolution >= 0.0) || !std::isfinite(args->config.resolution)) {
      throw InputError("--resolution: expected metres per pixel > 0 (or 0 for automatic), found " +
                       std::to_string(args->config.resolution));
    }
    args->config.color = parse_render_color(args->color);
    std::vector<std::string> files{args->map};
    if (!args->config.diff_map.empty()) files.push_back(args->config.diff_map);
    run_maybe_isolated(*isolate, files, [&] { draw(*args); });
  });
}

}  // namespace steadymap::cli
