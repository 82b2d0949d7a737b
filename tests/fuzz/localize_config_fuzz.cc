// libFuzzer harness: load_localize_config (`steadymap localize --config`: the localizer section and
// the mapper's partition sections).
#include "fuzz_util.h"
#include "steadymap/pipeline/localize_config.h"
#include "steadymap/pipeline/mapper_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "localize.yaml");
  steadymap::fuzz::accept_input_error([&] {
    const steadymap::LocalizeConfig c = steadymap::load_localize_config(path);
    if (!c.mapper_yaml.empty()) (void)steadymap::parse_mapper_config(c.mapper_yaml, path).validate();  // as localize does
  });
  return 0;
}
