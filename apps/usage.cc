#include "usage.h"

#include <iostream>
#include <string>

#include "steadymap/formats/core/error.h"

namespace steadymap::cli {

int usage_exit(CLI::App& app, const CLI::ParseError& error, const std::string& first_argument) {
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
  std::string what = error.what();
  if (command == &app && !first_argument.empty() && first_argument[0] != '-') {
    const CLI::App& root = app;
    std::string known;
    bool found = false;
    for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->check_name(first_argument);
    }
    if (!found) what = "unknown subcommand " + quote_input(first_argument) + " (subcommands: " + known + ")";
  }
  std::cerr << "steadymap: usage error: " << what << "\n"
            << CLI::Formatter().make_usage(command, name) << "Run '" << name << " --help' for more information.\n";
  return 2;
}

}  // namespace steadymap::cli
