// libFuzzer harness: read_gps_csv (gps/gps.csv).
#include "steadymap/converters/gps.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "gps.csv");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_gps_csv(path); });
  return 0;
}
