// libFuzzer harness: load_localize_config (`steadymap localize --config`: the localizer section and
// the mapper's partition sections); apps/commands/localizer_localize_config.cc is compiled in.
#include "commands/localizer_localize.h"
#include "fuzz_util.h"
#include "steadymap/mapper/mapper_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "localize.yaml");
  steadymap::fuzz::accept_input_error([&] {
    const steadymap::cli::LocalizeConfig c = steadymap::cli::load_localize_config(path);
    if (!c.mapper_yaml.empty()) (void)steadymap::parse_mapper_config(c.mapper_yaml, path).validate();  // as localize does
  });
  return 0;
}
