// The plot script is found relative to the executable (installed layout <prefix>/bin + <prefix>/share),
// STEADYMAP_PLOT_SCRIPT and STEADYMAP_PYTHON override it, and a missing script or interpreter leaves
// one warning line and the tables written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "steadymap/experiment/plot.h"
#include "steadymap/experiment/report.h"
#include "steadymap/formats/core/error.h"
#include "test_util.h"

namespace steadymap {
namespace {
namespace fs = std::filesystem;

// Sets an environment variable for one test and restores the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) had_ = true, old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST(PlotScript, FoundInShareBesideTheExecutablesFolder) {
  EXPECT_EQ(plot_script_path("/opt/steadymap/bin", ""), "/opt/steadymap/share/steadymap/plot_experiment.py");
  EXPECT_EQ(plot_script_path("/usr/bin", ""), "/usr/share/steadymap/plot_experiment.py");
  EXPECT_EQ(plot_script_path("/opt/steadymap/bin/", ""), "/opt/steadymap/share/steadymap/plot_experiment.py");
}

TEST(PlotScript, OverridesReplaceTheDefaults) {
  EXPECT_EQ(plot_script_path("/opt/steadymap/bin", "/home/me/plot.py"), "/home/me/plot.py");
  EXPECT_EQ(plot_python_path(""), "/usr/bin/python3");
  EXPECT_EQ(plot_python_path("/opt/py/bin/python3"), "/opt/py/bin/python3");
}

TEST(PlotScript, TheBuildTreeHasItBesideBin) {
  unsetenv("STEADYMAP_PLOT_SCRIPT");  // this test process only (ctest runs each test in its own)
  unsetenv("STEADYMAP_PYTHON");
  const PlotTools tools = plot_tools_from_environment();
  const fs::path want = fs::path(STEADYMAP_BINARY_DIR) / "share" / "steadymap" / "plot_experiment.py";
  EXPECT_EQ(fs::path(tools.script), want.lexically_normal());
  EXPECT_TRUE(fs::is_regular_file(tools.script)) << tools.script;
  EXPECT_EQ(tools.python, "/usr/bin/python3");
}

TEST(PlotScript, EnvironmentOverridesAreHonoured) {
  ScopedEnv script("STEADYMAP_PLOT_SCRIPT", "/nonexistent/plot_experiment.py");
  ScopedEnv python("STEADYMAP_PYTHON", "/nonexistent/python3");
  const PlotTools tools = plot_tools_from_environment();
  EXPECT_EQ(tools.script, "/nonexistent/plot_experiment.py");
  EXPECT_EQ(tools.python, "/nonexistent/python3");
}

// One finished run, enough for the tables and the figures.
std::vector<RunResult> one_result() {
  RunResult r;
  r.job.id = "run_000";
  r.job.map_traversal = "trav0";
  r.job.map_type = "static";
  r.job.method = "combined";
  r.job.localization_traversal = "trav1";
  r.ate_rmse = 0.25;
  r.rpe_rmse = 0.125;
  r.converged = true;
  return {r};
}

TEST(PlotScript, MissingScriptIsOneWarningAndTheTablesAreWritten) {
  const fs::path dir = test::scratch_dir("plot_missing_script");
  ScopedEnv script("STEADYMAP_PLOT_SCRIPT", (dir / "no_such_plot.py").string());
  ExperimentPlan plan;
  plan.out_dir = dir.string();
  std::ostringstream warnings;
  const std::string md = write_reports(plan, one_result(), warnings);
  EXPECT_NE(md.find("| combined | 0.2500 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "results.md"));
  EXPECT_TRUE(fs::exists(dir / "results.csv"));
  EXPECT_FALSE(fs::exists(dir / "fig3_boxplot.png"));
  EXPECT_EQ(warnings.str(), "steadymap: warning: no figures: the plot script " + (dir / "no_such_plot.py").string() +
                                " is missing (installed as share/steadymap/plot_experiment.py; STEADYMAP_PLOT_SCRIPT overrides)\n");
}

TEST(PlotScript, MissingPythonIsOneWarning) {
  const fs::path dir = test::scratch_dir("plot_missing_python");
  const PlotTools tools{"/nonexistent/python3", plot_tools_from_environment().script};
  std::ostringstream warnings;
  EXPECT_FALSE(make_figures(tools, (dir / "results.csv").string(), dir.string(), warnings));
  EXPECT_EQ(warnings.str(), "steadymap: warning: no figures: no Python interpreter at /nonexistent/python3"
                            " (install python3-matplotlib; STEADYMAP_PYTHON overrides)\n");
}

TEST(PlotScript, FailingScriptIsAnErrorNamingItsLog) {
  const fs::path dir = test::scratch_dir("plot_failing_script");
  test::write_text(dir / "fail.py", "import sys\nprint('plot: broken')\nsys.exit(3)\n");
  std::ostringstream warnings;
  try {
    make_figures({"/usr/bin/python3", (dir / "fail.py").string()}, (dir / "results.csv").string(), dir.string(), warnings);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "plot.log").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_bytes(dir / "plot.log").size(), std::string("plot: broken\n").size());
}

}  // namespace
}  // namespace steadymap
