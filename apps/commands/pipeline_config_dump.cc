// steadymap config dump build|localize|experiment: the defaults as commented YAML, printed
// by the configuration readers' own dumps (the config table), so a dump is a valid --config file.
#include <iostream>
#include <memory>
#include <string>

#include "commands/commands.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/mapper_config.h"
#ifdef STEADYMAP_WITH_EXPERIMENT
#include "steadymap/experiment/config.h"
#endif

namespace steadymap::cli {

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "Configuration defaults");
  config->require_subcommand(1);
  auto* dump = config->add_subcommand("dump", "Print the defaults of build, localize or experiment as commented YAML (a valid --config file)");
  auto which = std::make_shared<std::string>();
  dump->add_option("which", *which, "build | localize | experiment")->required();
  dump->callback([which] {
    if (*which == "build") {
      std::cout << dump_mapper_config_yaml(MapperConfig{});
    } else if (*which == "localize") {
      std::cout << dump_localize_config_yaml(LocalizeConfig{});
#ifdef STEADYMAP_WITH_EXPERIMENT
    } else if (*which == "experiment") {
      std::cout << dump_experiment_config_yaml(ExperimentConfig{});
#endif
    } else {
      throw InputError("config dump: expected build, localize or experiment, found '" + *which + "'");
    }
  });
}

}  // namespace steadymap::cli
