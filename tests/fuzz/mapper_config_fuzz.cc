// libFuzzer harness: load_mapper_config (`steadymap build --config`, and the partition sections of
// `steadymap localize --config`), then its validation.
#include "steadymap/pipeline/mapper_config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "build.yaml");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::load_mapper_config(path).validate(); });
  return 0;
}
