#include <iostream>

#include "commands.h"
#include "inspectors_isolate.h"
#include "output_roles.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/io/archive_check.h"
#include "steadymap/formats/io/archive_migrate.h"

namespace steadymap::cli {

void add_migrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("migrate", "Rewrite a map archive (format 1 or 2) in format 2, cell for cell the same map");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  reads(cmd->add_option("map", *in, "Map archive to read (.h5)"))->required();
  writes(cmd->add_option("-o,--output", *out, "Archive to write (.h5, format 2)"))->required();
  const auto isolate = add_isolate_option(cmd);
  cmd->callback([=] {
    // Format 1 keeps structures libhdf5 parses without checksums (formats/SCHEMA.md "What is
    // guaranteed"): a crafted one can crash or hang the library, so it is always read in a child.
    const bool format1 = check_superblock(*in).version < 2;
    run_maybe_isolated(*isolate, {*in}, [&] {
      const MigrateResult r = migrate_archive(*in, *out);
      std::cout << "migrate: " << *in << " (format " << r.from_major << "." << r.from_minor << ") -> " << *out << " (format "
                << kArchiveVersionMajor << "." << kArchiveVersionMinor << "), " << r.submaps << " submaps, " << r.cells
                << " cells\n";
    }, format1);
  });
}

}  // namespace steadymap::cli
