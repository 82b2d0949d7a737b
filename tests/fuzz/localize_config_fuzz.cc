// libFuzzer harness: load_localize_config (`steadymap localize --config`: the localizer and quality
// sections and those of how scans are prepared).
#include "fuzz_util.h"
#include "steadymap/pipeline/localize_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "localize.yaml");
  steadymap::fuzz::accept_input_error([&] {
    (void)steadymap::load_localize_config(path);
  });
  return 0;
}
