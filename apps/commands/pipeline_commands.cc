// Registers the pipeline module's subcommands (main.cc calls add_pipeline_commands once).
#include "commands.h"

namespace steadymap::cli {

void add_build_command(CLI::App& app);            // pipeline_build.cc
void add_partition_score_command(CLI::App& app);  // pipeline_partition_score.cc
void add_localize_command(CLI::App& app);         // pipeline_localize.cc
void add_merge_command(CLI::App& app);            // pipeline_merge.cc

void add_pipeline_commands(CLI::App& app) {
  add_build_command(app);
  add_partition_score_command(app);
  add_localize_command(app);
  add_merge_command(app);
}

}  // namespace steadymap::cli
