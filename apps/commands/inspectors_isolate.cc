#include "inspectors_isolate.h"

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "number_checks.h"
#include "steadymap/formats/error.h"
#include "steadymap/inspectors/isolate.h"

namespace steadymap::cli {
namespace {

/// The exit status main() would give for what `work` does (main.cc).
int exit_status_of(const std::function<void()>& work) {
  try {
    work();
    return 0;
  } catch (const ExitCode& e) {
    return e.code;
  } catch (const InputError& e) {
    std::cerr << "steadymap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "steadymap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "steadymap: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace

std::shared_ptr<IsolateOption> add_isolate_option(CLI::App* cmd) {
  auto option = std::make_shared<IsolateOption>();
  cmd->add_flag("--isolate", option->enabled,
                "Read the archives in a child process: a crash of the HDF5 library on a corrupt file becomes exit 2");
  checked(cmd->add_option("--isolate-timeout", option->timeout_seconds,
                          "With --isolate: stop the child after this many seconds, exit 2 (0: no limit)"),
          {0, 1e6, "s", false, true})
      ->capture_default_str();
  return option;
}

void run_maybe_isolated(const IsolateOption& option, const std::string& files, const std::function<void()>& work) {
  if (!option.enabled) return work();
  const int code = run_isolated({files, option.timeout_seconds}, [&] { return exit_status_of(work); });
  if (code != 0) throw ExitCode{code};
}

}  // namespace steadymap::cli
