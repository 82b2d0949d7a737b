// libFuzzer harness: read_ins_csv (gps/ins.csv).
#include "steadymap/converters/ins.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "ins.csv");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_ins_csv(path); });
  return 0;
}
