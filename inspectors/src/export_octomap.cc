// OctoMap .bt and .ot exports (see exporters.h): one voxel per cell, submap by submap, pruned as it goes.
#include <cerrno>
#include <cstring>
#include <fstream>

#include <octomap/OcTree.h>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/exporters.h"

namespace steadymap {
namespace {

void insert_submap(const Submap& submap, double voxel_size, const std::string& map_path, octomap::OcTree* tree,
                   ExportStats* stats) {
  for (std::size_t i = 0; i < submap.cells.size(); ++i) {
    const NdtCell& c = submap.cells[i];
    ++stats->cells_read;
    if (c.log_odds == 0.0f) {  // Neither occupied nor free: unknown in OctoMap's terms.
      ++stats->skipped;
      continue;
    }
    const Eigen::Vector3d centre = cell_center(submap.keys[i], voxel_size);
    octomap::OcTreeKey key;
    if (!tree->coordToKeyChecked(octomap::point3d(float(centre.x()), float(centre.y()), float(centre.z())), key)) {
      throw InputError(located(map_path, "/submaps/" + submap_group_name(submap.key),
                               "cell centre " + std::to_string(centre.x()) + " " + std::to_string(centre.y()) + " " +
                                   std::to_string(centre.z()) + " lies outside OctoMap's +-32768-voxel range"));
    }
    // OctoMap clamps the value to its thresholds (opened to the archive's clamp for .ot); only the
    // sign survives writeBinary (.bt).
    tree->setNodeValue(key, c.log_odds, /*lazy_eval=*/true);
    ++stats->written;
    if (c.log_odds > 0) {
      ++stats->occupied;
    } else {
      ++stats->free;
    }
  }
}

/// The tree of the whole map; `full`: OctoMap's clamping opened to the archive's, for .ot.
ExportStats fill_tree(const std::string& map_path, MapFrame frame, bool full, octomap::OcTree* tree_out);

}  // namespace

ExportStats export_octomap(const std::string& map_path, const std::string& out_path, MapFrame frame) {
  octomap::OcTree tree(ArchiveReader(map_path).metadata().voxel_size);
  const ExportStats stats = fill_tree(map_path, frame, false, &tree);
  write_atomically(out_path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(located(out_path, "", std::string("cannot create output file: ") + std::strerror(errno)));
    errno = 0;
    if (!tree.writeBinary(out) || !out.flush()) {
      throw InputError(located(out_path, "", "octomap::OcTree::writeBinary failed: " + system_reason("octomap gave no reason")));
    }
  });
  return stats;
}

ExportStats export_octomap_full(const std::string& map_path, const std::string& out_path, MapFrame frame) {
  octomap::OcTree tree(ArchiveReader(map_path).metadata().voxel_size);
  const ExportStats stats = fill_tree(map_path, frame, true, &tree);
  write_atomically(out_path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(located(out_path, "", std::string("cannot create output file: ") + std::strerror(errno)));
    errno = 0;
    if (!tree.write(out) || !out.flush()) {
      throw InputError(located(out_path, "", "octomap::OcTree::write failed: " + system_reason("octomap gave no reason")));
    }
  });
  return stats;
}

namespace {

ExportStats fill_tree(const std::string& map_path, MapFrame frame, bool full, octomap::OcTree* tree_out) {
  octomap::OcTree& tree = *tree_out;
  const ArchiveReader reader(map_path);
  const double voxel = reader.metadata().voxel_size;
  if (full) {
    const double clamp = reader.metadata().occupancy.clamp;
    tree.setClampingThresMin(octomap::probability(-clamp));
    tree.setClampingThresMax(octomap::probability(clamp));
  }
  ExportStats stats;
  for (const SubmapInfo& info : reader.index()) {
    insert_submap(to_frame(frame, reader.load_submap(info.key)), voxel, map_path, &tree, &stats);
    tree.updateInnerOccupancy();
    tree.prune();
  }
  return stats;
}

}  // namespace
}  // namespace steadymap
