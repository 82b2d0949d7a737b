// The scripts of --emit slurm|parallel (emit.h).
#include "steadymap/experiment/emit.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "steadymap/formats/util/shell_words.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace fs = std::filesystem;
namespace {

struct Emit {
  const ExperimentPlan& plan;
  const ClusterRunConfig& cluster;
  std::string exe, dir, workdir;
  std::vector<PlanStage> stages;

  std::string path(const std::string& name) const { return (fs::path(dir) / name).string(); }
  std::string jobs_file(const PlanStage& s) const { return path(s.name + ".jobs"); }
  /// `steadymap <rerun> --job "$job"`: what every task runs.
  std::string job_command(const std::string& job_word) const {
    return shell_words({exe}) + " " + shell_words(plan.rerun) + " --job " + job_word;
  }
  std::string stages_line() const {
    std::string line;
    for (std::size_t i = 0; i < stages.size(); ++i) {
      line += (i ? ", " : "") + std::to_string(i + 1) + " " + stages[i].name + " (" + std::to_string(stages[i].jobs.size()) + " jobs)";
    }
    return line + (plan.report.empty() ? "" : ", then the report");
  }
  int cpus(const PlanStage& s) const { return cluster.cpus > 0 ? cluster.cpus : s.cpus; }
};

void write_script(const std::string& path, const std::string& text) {
  write_text_atomically(path, [&](std::ostream& o) { o << text; });
  ::chmod(path.c_str(), 0755);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// <stage>.jobs; a changed list makes the stage's GNU parallel joblog stale (it counts by line).
void write_job_lists(const Emit& e) {
  for (const PlanStage& s : e.stages) {
    std::string text;
    for (const ExperimentJob* job : s.jobs) text += job->id + "\n";
    if (read_file(e.jobs_file(s)) != text) fs::remove(e.path(s.name + ".joblog"));
    write_text_atomically(e.jobs_file(s), [&](std::ostream& o) { o << text; });
  }
}

std::string sbatch_header(const Emit& e, const std::string& name, const std::string& log, int cpus) {
  std::string h = "#SBATCH --job-name=steadymap-" + name + "\n#SBATCH --chdir=" + e.workdir + "\n#SBATCH --output=" +
                  e.path("logs/" + log) + "\n#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n#SBATCH --mem=" + e.cluster.memory +
                  "\n#SBATCH --time=" + e.cluster.time + "\n";
  if (!e.cluster.partition.empty()) h += "#SBATCH --partition=" + e.cluster.partition + "\n";
  for (const std::string& a : e.cluster.sbatch_args) h += "#SBATCH " + a + "\n";
  return h;
}

std::string stage_sbatch(const Emit& e, std::size_t i) {
  const PlanStage& s = e.stages[i];
  const std::string list = shell_word(e.jobs_file(s));
  return "#!/bin/sh\n# steadymap --emit slurm: stage " + std::to_string(i + 1) + " of " + std::to_string(e.stages.size()) + ", " + s.name +
         ", " + std::to_string(s.jobs.size()) + " jobs of " + e.plan.out_dir +
         "/plan.json.\n# submit.sh submits it as a job array: task i runs the job on line i + 1 of " + s.name +
         ".jobs (+ STEADYMAP_TASK_OFFSET\n# when the stage is split into arrays of at most max_array_size tasks).\n" +
         sbatch_header(e, s.name, s.name + "_%A_%a.log", e.cpus(s)) +
         "set -eu\n"
         "line=$((SLURM_ARRAY_TASK_ID + ${STEADYMAP_TASK_OFFSET:-0} + 1))\n"
         "job=$(sed -n \"${line}p\" " + list + ")\n"
         "[ -n \"$job\" ] || { echo \"steadymap: no job on line $line of " + s.name + ".jobs\" >&2; exit 2; }\n"
         "exec " + e.job_command("\"$job\"") + "\n";
}

std::string report_sbatch(const Emit& e) {
  return "#!/bin/sh\n# steadymap --emit slurm: the report, after every stage.\n" + sbatch_header(e, "report", "report_%j.log", 1) +
         "set -eu\nexec " + shell_words({e.exe}) + " " + shell_words(e.plan.report) + "\n";
}

/// The sbatch lines of stage i (several arrays when it has more than max_array_size tasks); each
/// sets the shell variable s<i> to its job ids joined by ':' (for the next stage's afterok).
std::string submit_stage(const Emit& e, std::size_t i, const std::string& script) {
  const std::size_t n = e.stages[i].jobs.size(), chunk = static_cast<std::size_t>(e.cluster.max_array_size);
  const std::string var = "s" + std::to_string(i + 1);
  const std::string after = i == 0 ? "" : " --dependency=afterok:$s" + std::to_string(i) + " --kill-on-invalid-dep=yes";
  const std::string throttle = e.cluster.max_running > 0 ? "%" + std::to_string(e.cluster.max_running) : "";
  std::string out = var + "=\"\"\n";
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t count = std::min(chunk, n - first);
    const std::string offset = first == 0 ? "" : " --export=ALL,STEADYMAP_TASK_OFFSET=" + std::to_string(first);
    out += var + "=\"${" + var + ":+$" + var + ":}$(submit \"$@\"" + after + offset + " --array=0-" + std::to_string(count - 1) + throttle +
           " " + script + ")\"\n";
  }
  return out;
}

std::string write_slurm(const Emit& e) {
  fs::create_directories(fs::path(e.dir) / "logs");
  std::string submit =
      "#!/bin/sh\n# steadymap --emit slurm: submits the stages of " + e.plan.out_dir + "/plan.json in order, each after the one\n"
      "# before succeeded (afterok; a failed stage cancels the rest): " + e.stages_line() + ".\n"
      "# Run it again to resume: jobs whose results are fresh exit at once. Its arguments go to every\n"
      "# sbatch call, e.g. ./submit.sh --account=lab. Logs: " + e.path("logs") + "/<stage>_<job>_<task>.log\n"
      "set -eu\ncd " + shell_word(e.dir) + "\n"
      "submit() {  # sbatch ARGS...: the job id\n  id=$(sbatch --parsable \"$@\")\n  echo \"${id%%;*}\"\n}\n";
  std::string ids;
  for (std::size_t i = 0; i < e.stages.size(); ++i) {
    const std::string script = std::to_string(i + 1) + "_" + e.stages[i].name + ".sbatch";
    write_script(e.path(script), stage_sbatch(e, i));
    submit += submit_stage(e, i, script);
    ids += std::string(i ? ", " : "") + e.stages[i].name + " $s" + std::to_string(i + 1);
  }
  if (!e.plan.report.empty()) {
    const std::string script = std::to_string(e.stages.size() + 1) + "_report.sbatch";
    write_script(e.path(script), report_sbatch(e));
    submit += "r=$(submit \"$@\" --dependency=afterok:$s" + std::to_string(e.stages.size()) + " --kill-on-invalid-dep=yes " + script + ")\n";
    ids += ", report $r";
  }
  submit += "echo \"steadymap: submitted " + ids + "\"\n";
  write_script(e.path("submit.sh"), submit);
  return e.path("submit.sh");
}

std::string write_parallel(const Emit& e) {
  std::string run =
      "#!/bin/sh\n# steadymap --emit parallel: the stages of " + e.plan.out_dir + "/plan.json with GNU parallel, in order: " + e.stages_line() +
      ".\n# A stage whose jobs did not all succeed stops the script. Run it again to resume: each stage's joblog\n"
      "# (--resume-failed) skips finished jobs and retries failed ones, and a fresh job exits at once anyway.\n"
      "# Its arguments go to every parallel call, e.g. -S host1,host2 for machines that see the same paths.\n"
      "set -eu\ncd " + shell_word(e.workdir) + "\n";
  for (const PlanStage& s : e.stages) {
    const std::string jobs = e.cluster.max_running > 0 ? std::to_string(e.cluster.max_running) : std::to_string(100 / e.cpus(s)) + "%";
    run += "parallel --joblog " + shell_word(e.path(s.name + ".joblog")) + " --resume-failed -j " + jobs + " -q \"$@\" " + e.job_command("{}") +
           " :::: " + shell_word(e.jobs_file(s)) + "\n";
  }
  if (!e.plan.report.empty()) run += shell_words({e.exe}) + " " + shell_words(e.plan.report) + "\n";
  write_script(e.path("run.sh"), run);
  return e.path("run.sh");
}

}  // namespace

ClusterEngine parse_cluster_engine(const std::string& name) {
  if (name == "slurm") return ClusterEngine::kSlurm;
  if (name == "parallel") return ClusterEngine::kParallel;
  throw InputError("--emit: expected 'slurm' or 'parallel' (then the folder for the scripts), found " + quote_input(name));
}

std::string emit_cluster_scripts(const ExperimentPlan& plan, ClusterEngine engine, const ClusterRunConfig& cluster, const std::string& exe,
                                 const std::string& dir, const std::string& workdir) {
  if (std::string error = cluster.validate(); !error.empty()) throw InputError("--emit: " + error);
  if (plan.rerun.empty()) throw InputError("--emit: the plan has no command that reruns it");
  Emit e{plan, cluster, exe, fs::absolute(dir).lexically_normal().string(), fs::absolute(workdir).lexically_normal().string(),
         plan_stages(plan)};
  fs::create_directories(e.dir);
  write_job_lists(e);
  return engine == ClusterEngine::kSlurm ? write_slurm(e) : write_parallel(e);
}

}  // namespace steadymap
