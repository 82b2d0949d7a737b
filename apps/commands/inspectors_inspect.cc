#include <iostream>

#include "commands.h"
#include "inspectors_isolate.h"
#include "steadymap/inspectors/inspect.h"

namespace steadymap::cli {

void add_inspect_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "Print what a map archive holds: version, parameters, frame, submaps, totals");
  auto map = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto index_only = std::make_shared<bool>(false);
  cmd->add_option("map", *map, "Map archive (.h5)")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  cmd->add_flag("--index-only", *index_only, "Read only the submap index, not the cells (fast on huge maps)");
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([=] {
    run_maybe_isolated(*isolate, {*map}, [&] {
      const ArchiveSummary summary = summarize_archive(*map, !*index_only);
      std::cout << (*json ? summary_to_json(summary) + "\n" : summary_to_text(summary));
    });
  });
}

}  // namespace steadymap::cli
