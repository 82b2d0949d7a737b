// Registers the converters module's subcommands (main.cc calls add_converters_commands once).
#include "commands.h"

namespace steadymap::cli {

void add_align_gt_command(CLI::App& app);  // converters_align_gt.cc
void add_cloud_command(CLI::App& app);     // converters_cloud.cc
void add_export_bag_command(CLI::App& app);  // converters_export_bag.cc

void add_converters_commands(CLI::App& app) {
  add_align_gt_command(app);
  add_cloud_command(app);
  add_export_bag_command(app);
}

}  // namespace steadymap::cli
