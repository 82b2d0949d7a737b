#include "quiet.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace steadymap::cli {
namespace {

void add_flags(CLI::App& app, const std::shared_ptr<bool>& requested) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_option_no_throw("--quiet") == nullptr) {
      sub->add_flag_callback(
          sub->get_option_no_throw("-q") == nullptr ? "-q,--quiet" : "--quiet", [requested] { *requested = true; },
          "No output but errors: the exit status tells");
    }
    add_flags(*sub, requested);
  }
}

}  // namespace

std::function<void()> add_quiet_flags(CLI::App& app) {
  auto requested = std::make_shared<bool>(false);
  add_flags(app, requested);
  // The root's parse-complete callback runs once parsing succeeded (help, version and usage errors
  // have been thrown by then) and before any command's callback: `-q --help` still prints the help.
  return [requested] {
    if (!*requested) return;
    std::cout.flush();
    std::fflush(stdout);
    if (std::freopen("/dev/null", "w", stdout) == nullptr) std::cout.setstate(std::ios::badbit);
  };
}

}  // namespace steadymap::cli
