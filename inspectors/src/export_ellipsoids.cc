// The NDT ellipsoid export (export.h): one closed triangle mesh per Gaussian, for mesh viewers.
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/export.h"

namespace steadymap {
namespace {

/// The unit icosahedron: 12 vertices, 20 outward-facing triangles.
struct Icosahedron {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Icosahedron() {
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    for (const Eigen::Vector3d& v : {Eigen::Vector3d(-1, p, 0), Eigen::Vector3d(1, p, 0), Eigen::Vector3d(-1, -p, 0),
                                     Eigen::Vector3d(1, -p, 0), Eigen::Vector3d(0, -1, p), Eigen::Vector3d(0, 1, p),
                                     Eigen::Vector3d(0, -1, -p), Eigen::Vector3d(0, 1, -p), Eigen::Vector3d(p, 0, -1),
                                     Eigen::Vector3d(p, 0, 1), Eigen::Vector3d(-p, 0, -1), Eigen::Vector3d(-p, 0, 1)}) {
      vertices.push_back(v.normalized());
    }
  }
};

template <typename T>
void append(std::string* out, T value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof value);  // the hosts we build for are little-endian
}

}  // namespace

ExportStats export_ellipsoids(const std::string& map_path, const std::string& out_path, double sigma, MapFrame frame) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw InputError("--sigma: expected a positive number of standard deviations, found " + std::to_string(sigma));
  }
  const ArchiveReader reader(map_path);
  const ArchiveMetadata& m = reader.metadata();
  const Icosahedron ico;
  ExportStats stats;
  std::string vertices, faces;
  std::uint32_t n = 0;
  for (const SubmapInfo& info : reader.index()) {
    const Submap submap = to_frame(frame, reader.load_submap(info.key));
    for (std::size_t i = 0; i < submap.cells.size(); ++i) {
      const NdtCell& c = submap.cells[i];
      ++stats.cells_read;
      Eigen::Vector3d mean_offset;
      Eigen::Matrix3d covariance;
      if (!(c.log_odds > 0) || !cell_gaussian(c, m.gaussian, &mean_offset, &covariance)) {
        ++stats.skipped;
        continue;
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
      const Eigen::Matrix3d A = eig.eigenvectors() * (sigma * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt()).asDiagonal();
      const Eigen::Vector3d mean = cell_center(submap.keys[i], m.voxel_size) + mean_offset;
      const std::uint32_t base = n * static_cast<std::uint32_t>(ico.vertices.size());
      for (const Eigen::Vector3d& v : ico.vertices) {
        const Eigen::Vector3d p = mean + A * v;
        for (int a = 0; a < 3; ++a) append(&vertices, static_cast<float>(p[a]));
      }
      // A reflection (det A < 0) would turn the faces inside out: keep them facing outwards.
      const bool flip = A.determinant() < 0;
      for (const auto& f : ico.faces) {
        append(&faces, std::uint8_t{3});
        append(&faces, base + f[0]);
        append(&faces, base + (flip ? f[2] : f[1]));
        append(&faces, base + (flip ? f[1] : f[2]));
      }
      ++n;
      ++stats.written;
      ++stats.occupied;
    }
  }
  write_atomically(out_path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(located(out_path, "", std::string("cannot create output file: ") + std::strerror(errno)));
    out << "ply\nformat binary_little_endian 1.0\n"
        << "comment steadymap NDT ellipsoids of " << map_path << " at " << sigma << " sigma (world frame "
        << to_string(frame) << ", metres)\n"
        << "element vertex " << std::uint64_t{n} * ico.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << std::uint64_t{n} * ico.faces.size() << "\nproperty list uchar uint vertex_indices\nend_header\n";
    out.write(vertices.data(), static_cast<std::streamsize>(vertices.size()));
    out.write(faces.data(), static_cast<std::streamsize>(faces.size()));
    errno = 0;
    if (!out.flush()) throw InputError(located(out_path, "", "cannot write: " + system_reason("disk full or I/O error?")));
  });
  return stats;
}

}  // namespace steadymap
