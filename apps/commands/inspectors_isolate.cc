#include "inspectors_isolate.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "number_checks.h"
#include "steadymap/formats/core/error.h"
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
  option->timeout = checked(cmd->add_option("--isolate-timeout", option->timeout_seconds,
                                            "With --isolate: stop the child after this many seconds, exit 2 (0: no limit; "
                                            "default: 20 s + 1 s per MiB read)"),
                            {0, 1e6, "s", false, true});
  return option;
}

unsigned default_isolate_timeout(const std::vector<std::string>& files) {
  std::uintmax_t bytes = 0;
  for (const std::string& f : files) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(f, ec);
    if (!ec) bytes += size;
  }
  return 20 + static_cast<unsigned>(std::min<std::uintmax_t>(bytes >> 20, 1000000));
}

void run_maybe_isolated(const IsolateOption& option, const std::vector<std::string>& files,
                        const std::function<void()>& work, bool force) {
  if (!option.enabled && !force) return work();
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  const unsigned timeout = option.timeout && option.timeout->count() > 0 ? option.timeout_seconds : default_isolate_timeout(files);
  const int code = run_isolated({names, timeout}, [&] { return exit_status_of(work); });
  if (code != 0) throw ExitCode{code};
}

}  // namespace steadymap::cli
