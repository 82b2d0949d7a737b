#include "steadymap/experiment/plot.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "steadymap/experiment/process.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDefaultPython = "/usr/bin/python3";  // Debian's, with python3-numpy / -matplotlib
constexpr const char* kScriptBesideExe = "../share/steadymap/plot_experiment.py";

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

std::string plot_script_path(const std::string& exe_dir, const std::string& script_override) {
  if (!script_override.empty()) return script_override;
  return (fs::path(exe_dir) / kScriptBesideExe).lexically_normal().string();
}

std::string plot_python_path(const std::string& python_override) {
  return python_override.empty() ? kDefaultPython : python_override;
}

PlotTools plot_tools_from_environment() {
  PlotTools tools;
  tools.python = plot_python_path(environment("STEADYMAP_PYTHON"));
  const std::string script = environment("STEADYMAP_PLOT_SCRIPT");
  const std::string exe_dir = script.empty() ? fs::path(self_executable()).parent_path().string() : "";
  tools.script = plot_script_path(exe_dir, script);
  return tools;
}

bool make_figures(const PlotTools& tools, const std::string& results_csv, const std::string& out_dir,
                  std::ostream& warnings) {
  std::error_code ec;
  if (!fs::is_regular_file(tools.script, ec)) {
    warnings << "steadymap: warning: no figures: the plot script " << tools.script
             << " is missing (installed as share/steadymap/plot_experiment.py; STEADYMAP_PLOT_SCRIPT overrides)\n";
    return false;
  }
  if (access(tools.python.c_str(), X_OK) != 0) {
    warnings << "steadymap: warning: no figures: no Python interpreter at " << tools.python
             << " (install python3-matplotlib; STEADYMAP_PYTHON overrides)\n";
    return false;
  }
  const std::string log_path = (fs::path(out_dir) / "plot.log").string();
  fs::remove(log_path);
  if (spawn_and_wait(tools.python, {"-s", tools.script, results_csv, out_dir}, log_path) != 0) {
    throw InputError(located(log_path, "", "making the figures failed (python3-matplotlib installed?)"));
  }
  return true;
}

}  // namespace steadymap
