#include <iostream>

#include "commands.h"
#include "steadymap/formats/archive.h"
#include "steadymap/formats/archive_migrate.h"

namespace steadymap::cli {

void add_migrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("migrate", "Rewrite a map archive (format 1 or 2) in format 2, cell for cell the same map");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("map", *in, "Map archive to read (.h5)")->required();
  cmd->add_option("-o,--output", *out, "Archive to write (.h5, format 2)")->required();
  cmd->callback([=] {
    const MigrateResult r = migrate_archive(*in, *out);
    std::cout << "migrate: " << *in << " (format " << r.from_major << "." << r.from_minor << ") -> " << *out << " (format "
              << kArchiveVersionMajor << "." << kArchiveVersionMinor << "), " << r.submaps << " submaps, " << r.cells
              << " cells\n";
  });
}

}  // namespace steadymap::cli
