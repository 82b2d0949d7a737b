#include "quiet.h"

#include <cstdio>
#include <iostream>

namespace steadymap::cli {

void add_quiet_flags(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_option_no_throw("--quiet") == nullptr) {
      sub->add_flag_callback(
          sub->get_option_no_throw("-q") == nullptr ? "-q,--quiet" : "--quiet",
          [] {
            std::cout.flush();
            std::fflush(stdout);
            if (std::freopen("/dev/null", "w", stdout) == nullptr) std::cout.setstate(std::ios::badbit);
          },
          "No output but errors: the exit status tells");
    }
    add_quiet_flags(*sub);
  }
}

}  // namespace steadymap::cli
