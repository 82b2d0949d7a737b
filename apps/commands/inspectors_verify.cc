#include <iostream>

#include "commands.h"
#include "inspectors_isolate.h"
#include "steadymap/inspectors/verify.h"

namespace steadymap::cli {

// Exit status: 0 clean, 1 damaged, 2 unreadable (missing, not HDF5, not an archive, unknown version).
void add_verify_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "verify", "Check a map archive: structure, every checksum and digest, value ranges (exit 0 clean, 1 damaged, 2 unreadable)");
  auto map = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("map", *map, "Map archive (.h5)")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([=] {
    run_maybe_isolated(*isolate, {*map}, [&] {
      const VerifyReport report = verify_archive(*map);
      std::cout << (*json ? verify_to_json(report) + "\n" : verify_to_text(report)) << std::flush;
      if (report.exit_code() != 0) throw ExitCode{report.exit_code()};
    });
  });
}

}  // namespace steadymap::cli
