// libFuzzer harness: LabelTable::load (the partition's label table YAML).
#include "steadymap/partition/label_table.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "labels.yaml");
  steadymap::fuzz::accept_input_error([&] {
    const steadymap::LabelTable table = steadymap::LabelTable::load(path);
    for (std::uint32_t label = 0; label < 300; ++label) (void)table.class_of(label);
  });
  return 0;
}
