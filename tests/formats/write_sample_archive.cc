// Writes the sample archive and, beside it, the raw points of every cell (one "submap cell x y z"
// line per point) so that an independent reader (h5py) can recompute the statistics. Before it
// writes the points it checks that the archive reads back with the known submaps and cells.
#include <cstdio>
#include <string>

#include "formats/sample_archive.h"
#include "known_answer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const auto sample = steadymap::testing::make_sample_archive();
  steadymap::write_archive(dir + "/sample.h5", sample.metadata, sample.submaps);
  const steadymap::ArchiveReader reader(dir + "/sample.h5");
  using steadymap::test::assert_known_answer;
  assert_known_answer(reader.index().size() == sample.submaps.size(),
                      "sample.h5: " + std::to_string(sample.submaps.size()) + " submaps, found " +
                          std::to_string(reader.index().size()));
  for (const auto& submap : sample.submaps) {
    const std::size_t cells = reader.load_submap(submap.key).keys.size();
    assert_known_answer(cells == submap.keys.size(), "sample.h5 " + steadymap::submap_group_name(submap.key) + ": " +
                                                         std::to_string(submap.keys.size()) + " cells, found " +
                                                         std::to_string(cells));
  }
  FILE* f = std::fopen((dir + "/sample_points.txt").c_str(), "w");
  if (!f) return 1;
  for (std::size_t s = 0; s < sample.submaps.size(); ++s) {
    const auto& key = sample.submaps[s].key;
    for (std::size_t c = 0; c < sample.cell_points[s].size(); ++c) {
      const auto& k = sample.submaps[s].keys[c];
      for (const auto& p : sample.cell_points[s][c]) {
        std::fprintf(f, "%s %d %d %d %.9f %.9f %.9f\n", steadymap::submap_group_name(key).c_str(), k.x, k.y, k.z, p.x(),
                     p.y(), p.z());
      }
    }
  }
  std::fclose(f);
  return 0;
}
