// Writes the archive fuzzer's format-2 seed (corpus/archive/small_v2.h5, 11 KB): the formats test
// sample cut down to two submaps of six cells. corpus/archive/small.h5 is the format-1 seed that
// this program wrote before format 2 (commit 169fbf6); it stays, so both formats are fuzzed.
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
