#include "usage.h"

#include <iostream>
#include <string>

namespace steadymap::cli {

int usage_exit(CLI::App& app, const CLI::ParseError& error) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(error);  // --help, --version
  // The command being parsed: the deepest subcommand the arguments reached.
  const CLI::App* command = &app;
  std::string name = "steadymap";
  for (;;) {
    const std::vector<CLI::App*> subs = command->get_subcommands();
    if (subs.empty()) break;
    command = subs.front();
    name += " " + command->get_name();
  }
  std::cerr << "steadymap: usage error: " << error.what() << "\n"
            << CLI::Formatter().make_usage(command, name) << "Run '" << name << " --help' for more information.\n";
  return 2;
}

}  // namespace steadymap::cli
