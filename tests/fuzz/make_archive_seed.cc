// Writes the archive fuzzer's seed (corpus/archive/small.h5): the formats test sample cut down to
// two submaps of a few cells, so that the seed stays well below 64 KB.
#include <cstdio>
#include <string>

#include "formats/sample_archive.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.h5\n", argv[0]);
    return 2;
  }
  auto sample = steadymap::testing::make_sample_archive();
  sample.submaps.resize(2);
  for (auto& s : sample.submaps) {
    s.keys.resize(6);
    s.cells.resize(6);
  }
  steadymap::write_archive(argv[1], sample.metadata, sample.submaps);
  return 0;
}
