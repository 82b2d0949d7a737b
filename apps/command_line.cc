#include "command_line.h"

namespace steadymap::cli {

std::vector<std::string> given_arguments(const CLI::App& command, const std::set<std::string>& except) {
  std::vector<std::string> words;
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() == 0 || option == command.get_help_ptr() || option == command.get_help_all_ptr()) continue;
    const std::string name = option->get_name();
    if (except.count(name)) continue;
    const bool positional = option->get_lnames().empty() && option->get_snames().empty();
    const std::vector<std::string>& values = option->results();
    if (option->get_items_expected_max() == 0) {  // a flag
      words.push_back(name);
      continue;
    }
    const int per_use = option->get_expected_min() == option->get_expected_max() && option->get_expected_min() > 1
                            ? option->get_expected_min()
                            : 1;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!positional && i % per_use == 0) words.push_back(name);
      words.push_back(values[i]);
    }
  }
  return words;
}

}  // namespace steadymap::cli
