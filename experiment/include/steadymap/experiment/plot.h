#pragma once
// The experiment's figures: scripts/plot_experiment.py, installed as share/steadymap/plot_experiment.py
// (and copied to <build>/share/steadymap/ at configure time), found at run time relative to the
// executable, <exe_dir>/../share/steadymap/plot_experiment.py. It runs under Debian's /usr/bin/python3,
// the interpreter that has python3-numpy and python3-matplotlib (scripts/install_deps.sh).
#include <ostream>
#include <string>

namespace steadymap {

/// What makes the figures: an interpreter and the plot script.
struct PlotTools {
  std::string python;  ///< Interpreter, an absolute path: $STEADYMAP_PYTHON, else /usr/bin/python3.
  std::string script;  ///< plot_experiment.py: $STEADYMAP_PLOT_SCRIPT, else next to the executable.
};

/// The plot script of an executable in `exe_dir`: `script_override` when non-empty (the value of
/// STEADYMAP_PLOT_SCRIPT), else <exe_dir>/../share/steadymap/plot_experiment.py, lexically normal.
std::string plot_script_path(const std::string& exe_dir, const std::string& script_override);

/// The interpreter: `python_override` when non-empty (the value of STEADYMAP_PYTHON), else /usr/bin/python3.
std::string plot_python_path(const std::string& python_override);

/// Both, for this process: its executable's folder (/proc/self/exe) and the two environment variables.
PlotTools plot_tools_from_environment();

/// Runs `python -s script results_csv out_dir` (fork/exec, its output in out_dir/plot.log) and returns
/// true. A missing script or interpreter is no error: one warning line on `warnings` names it and false
/// is returned. Throws InputError (naming plot.log) when the script runs and fails.
bool make_figures(const PlotTools& tools, const std::string& results_csv, const std::string& out_dir,
                  std::ostream& warnings);

}  // namespace steadymap
