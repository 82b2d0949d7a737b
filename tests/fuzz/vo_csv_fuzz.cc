// libFuzzer harness: read_vo_csv + chain_vo (vo/vo.csv).
#include "steadymap/converters/vo.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "vo.csv");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::chain_vo(steadymap::read_vo_csv(path)); });
  return 0;
}
