#pragma once
// `--isolate` and `--isolate-timeout` of the commands that read archives (inspect, diff, render,
// export, verify): the command's work runs in a child process (steadymap/inspectors/isolate.h).
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace steadymap::cli {

struct IsolateOption {
  bool enabled = false;
  unsigned timeout_seconds = 0;
};

/// Adds the two options to `cmd`.
std::shared_ptr<IsolateOption> add_isolate_option(CLI::App* cmd);

/// Runs `work` here, or with --isolate in a child process whose exceptions become exit statuses
/// the way main() maps them; a non-zero status of the child is thrown as ExitCode.
void run_maybe_isolated(const IsolateOption& option, const std::string& files, const std::function<void()>& work);

}  // namespace steadymap::cli
