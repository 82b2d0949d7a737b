// steadymap config dump build|localize|experiment: the defaults as commented YAML (issue 20).
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands/commands.h"
#ifdef STEADYMAP_WITH_EXPERIMENT
#include "steadymap/experiment/config.h"
#endif
#include "steadymap/formats/error.h"
#include "steadymap/pipeline/config_dump.h"

namespace steadymap::cli {
namespace {

#ifdef STEADYMAP_WITH_EXPERIMENT
std::string list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

std::string experiment_defaults() {
  const ExperimentConfig c;
  std::ostringstream out;
  out << "# steadymap experiment --config: every key with its default (ExperimentConfig,\n"
      << "# experiment/include/steadymap/experiment/config.h); configs/experiment.yaml is the paper's matrix.\n"
      << "data_dir: DATA_DIR                      # output folder of `steadymap simulate` (relative to this file; or --data)\n"
      << "map_types: " << list(c.map_types) << "          # maps built per mapping traversal: baseline, static\n"
      << "methods: " << list(c.methods) << "  # localisation methods (Table I)\n"
      << "particles: " << c.particles << "                          # NDT-MCL particles per localisation run\n"
      << "seed: " << c.seed << "                                 # base seed; run k uses seed + 1000*k\n"
      << "threads_per_job: " << c.threads_per_job << "                      # --threads of each job (0: the job's default)\n"
      << "build_args: " << list(c.build_args) << "                          # extra arguments for `steadymap build`\n"
      << "localize_args: " << list(c.localize_args) << "                       # extra arguments for `steadymap localize`\n";
  return out.str();
}
#endif

}  // namespace

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "Configuration defaults");
  config->require_subcommand(1);
  auto* dump = config->add_subcommand("dump", "Print the defaults of build, localize or experiment as commented YAML (a valid --config file)");
  auto which = std::make_shared<std::string>();
  dump->add_option("which", *which, "build | localize | experiment")->required();
  dump->callback([which] {
    if (*which == "build") std::cout << build_config_defaults_yaml();
    else if (*which == "localize") std::cout << localize_config_to_commented_yaml();
#ifdef STEADYMAP_WITH_EXPERIMENT
    else if (*which == "experiment") std::cout << experiment_defaults();
#endif
    else throw InputError("config dump: expected build, localize or experiment, found '" + *which + "'");
  });
}

}  // namespace steadymap::cli
