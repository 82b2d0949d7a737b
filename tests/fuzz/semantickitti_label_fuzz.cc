// libFuzzer harness: read_labels (.label, uint32 per point), with the right and a wrong expected count.
#include "steadymap/converters/semantickitti.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "000000.label");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_labels(path, size / 4); });
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_labels(path, 1000); });
  return 0;
}
