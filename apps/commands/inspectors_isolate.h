#pragma once
// `--isolate` and `--isolate-timeout` of the commands that read archives (inspect, diff, render,
// export, verify): the command's work runs in a child process (steadymap/inspectors/isolate.h).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace steadymap::cli {

struct IsolateOption {
  bool enabled = false;
  unsigned timeout_seconds = 0;        ///< --isolate-timeout as given (0: no limit)
  const CLI::Option* timeout = nullptr;  ///< the option, to tell "given" from the default
};

/// The child's time limit when --isolate-timeout is not given: 20 s plus 1 s per MiB of the files it
/// reads, a hundred times what reading them takes, so a hang on a crafted file ends.
unsigned default_isolate_timeout(const std::vector<std::string>& files);

/// Adds the two options to `cmd`.
std::shared_ptr<IsolateOption> add_isolate_option(CLI::App* cmd);

/// Runs `work` here, or with --isolate (or `force`) in a child process whose exceptions become exit
/// statuses the way main() maps them; a non-zero status of the child is thrown as ExitCode.
void run_maybe_isolated(const IsolateOption& option, const std::vector<std::string>& files,
                        const std::function<void()>& work, bool force = false);

}  // namespace steadymap::cli
