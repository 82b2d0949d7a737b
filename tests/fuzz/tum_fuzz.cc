// libFuzzer harness: read_tum (formats/io/tum.h).
#include "steadymap/formats/io/tum.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "poses.tum");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_tum(path); });
  return 0;
}
