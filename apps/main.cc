// steadymap: one executable, git-style subcommands. Each subcommand only parses its arguments and
// calls a library; any bad input surfaces here as one line on stderr and a non-zero exit status.
#include <csignal>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands/commands.h"
#include "output_roles.h"
#include "quiet.h"
#include "usage.h"
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"
#include "steadymap/formats/core/version.h"

int main(int argc, char** argv) {
  steadymap::skip_hdf5_exit_cleanup();  // a failed archive write must end in its error, not a crash
  steadymap::install_interrupt_cleanup();  // SIGINT / SIGTERM: temporaries removed, exit 130 / 143
  std::signal(SIGXFSZ, SIG_IGN);         // over the file-size limit: a write error (EFBIG), not a kill
  std::signal(SIGPIPE, SIG_IGN);         // a FIFO's reader gone: a write error (EPIPE), temporaries removed
  CLI::App app{"steadymap: lidar maps of what does not move (NDT-OM) and NDT-MCL localisation in them"};
  app.set_version_flag("--version", steadymap::writer_version_string());
  app.require_subcommand(1);
  app.fallthrough(false);
  using namespace steadymap::cli;
#ifdef STEADYMAP_WITH_CONVERTERS
  add_converters_commands(app);
#endif
#ifdef STEADYMAP_WITH_SIMULATOR
  add_simulate_command(app);
#endif
#ifdef STEADYMAP_WITH_PIPELINE
  add_pipeline_commands(app);
  add_config_command(app);
#endif
#ifdef STEADYMAP_WITH_INSPECTORS
  add_inspect_command(app);
  add_evaluate_command(app);
  add_diff_command(app);
  add_render_command(app);
  add_export_command(app);
  add_verify_command(app);
  add_migrate_command(app);
  add_realism_command(app);
#endif
#ifdef STEADYMAP_WITH_EXPERIMENT
  add_experiment_command(app);
#endif
  const std::function<void()> silence_if_quiet = add_quiet_flags(app);  // -q/--quiet on every command
  // Once the command line parsed and before any command runs: outputs never overwrite inputs.
  app.parse_complete_callback([&app, silence_if_quiet] {
    check_outputs_against_inputs(app);
    silence_if_quiet();
  });
  try {
    app.parse(argc, argv);
  } catch (const steadymap::cli::ExitCode& e) {
    return e.code;
  } catch (const CLI::ParseError& e) {  // usage errors: 2 with the usage line
    return usage_exit(app, e, argc > 1 ? argv[1] : "");
  } catch (const steadymap::InputError& e) {
    std::cerr << "steadymap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {  // names the path and the system's reason
    std::cerr << "steadymap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "steadymap: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
