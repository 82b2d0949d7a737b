#include "output_roles.h"

#include <map>

#include "steadymap/formats/output_guard.h"

namespace steadymap::cli {
namespace {

enum class Role { kReadsFile, kReadsFolder, kWrites };

std::map<const CLI::Option*, Role>& roles() {
  static std::map<const CLI::Option*, Role> table;
  return table;
}

CLI::Option* tag(CLI::Option* option, Role role) {
  roles()[option] = role;
  return option;
}

/// "--output" or the positional's name, as the user knows the option.
std::string option_name(const CLI::Option* option) {
  const std::string name = option->get_name(false, true);
  return name.empty() ? option->get_name() : name.substr(0, name.find(','));
}

void check_command(const CLI::App& command) {
  CommandInputs inputs;
  std::vector<std::pair<std::string, std::string>> outputs;  // option, path
  for (const CLI::Option* option : command.get_options()) {
    const auto it = roles().find(option);
    if (it == roles().end()) continue;
    for (const std::string& value : option->results()) {
      if (value.empty()) continue;
      switch (it->second) {
        case Role::kReadsFile: inputs.files.push_back(value); break;
        case Role::kReadsFolder: inputs.folders.push_back(value); break;
        case Role::kWrites: outputs.emplace_back(option_name(option), value); break;
      }
    }
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    refuse_output_over_inputs(outputs[i].second, outputs[i].first, inputs);
    // Outputs written earlier in the list count as inputs of the later ones: no two are one file.
    CommandInputs earlier;
    for (std::size_t j = 0; j < i; ++j) earlier.files.push_back(outputs[j].second);
    refuse_output_over_inputs(outputs[i].second, outputs[i].first, earlier);
  }
  for (const CLI::App* sub : command.get_subcommands()) check_command(*sub);
}

}  // namespace

CLI::Option* reads(CLI::Option* option) { return tag(option, Role::kReadsFile); }
CLI::Option* reads_folder(CLI::Option* option) { return tag(option, Role::kReadsFolder); }
CLI::Option* writes(CLI::Option* option) { return tag(option, Role::kWrites); }

void check_outputs_against_inputs(const CLI::App& app) {
  for (const CLI::App* command : app.get_subcommands()) check_command(*command);
}

}  // namespace steadymap::cli
