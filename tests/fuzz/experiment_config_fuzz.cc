// libFuzzer harness: read_experiment_config (experiment/config.h), with and without a required data_dir.
#include "steadymap/experiment/config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "experiment.yaml");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_experiment_config(path, true); });
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_experiment_config(path, false); });
  return 0;
}
