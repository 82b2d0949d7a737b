// Registers the mapper module's subcommands (main.cc calls add_mapper_commands once).
#include "commands.h"

namespace steadymap::cli {

#ifdef STEADYMAP_MAPPER_PIPELINE
void add_build_command(CLI::App& app);            // mapper_build.cc
void add_partition_score_command(CLI::App& app);  // mapper_partition_score.cc
#endif

void add_mapper_commands(CLI::App& app) {
#ifdef STEADYMAP_MAPPER_PIPELINE
  add_build_command(app);
  add_partition_score_command(app);
#else
  (void)app;  // built without the converters module: no traversal readers, so no build command
#endif
}

}  // namespace steadymap::cli
