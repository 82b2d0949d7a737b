#pragma once
// `steadymap diff A.h5 B.h5`: how two maps of the same place differ, submap by submap (memory: one
// submap of each). Cells are matched by key; A is the reference ("baseline"), B the other map.
//
// Comparable means same voxel size, same tiling (submap size and origin) and the same world frame
// (UTM zone, origin position and orientation within DiffConfig's tolerances). Anything else is an
// InputError "<B>: <object in B>: not comparable with <A>: <parameter> <value in A> in A, <value in
// B> in B" (e.g. "b.h5: /parameters@voxel_size: not comparable with a.h5: voxel size 0.6 m in A,
// 0.5 m in B"); `steadymap diff` prints it and exits 2.
// Differences that leave the cells comparable (sources, δm, writer, Gaussian or occupancy
// constants, frame wording) are returned as warnings.
//
// Identical = no cell only in A, none only in B, and every common cell bit-identical (N, mean,
// scatter, log-odds, class counts). Metadata warnings do not make maps different.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/io/archive_compare.h"
#include "steadymap/inspectors/export.h"

namespace steadymap {

/// Georeference origins closer than origin_tolerance_m (1 mm) and roll/pitch/yaw closer than
/// rotation_tolerance_rad (1e-6 rad) are the same frame (formats/io/archive_compare.h).
using DiffConfig = FrameTolerance;

/// Tallies of one submap or of the whole map. Means of the sums are taken over their counts.
struct DiffCounts {
  std::uint64_t cells_a = 0, cells_b = 0;        ///< Cells in A, in B.
  std::uint64_t only_a = 0, only_b = 0;          ///< Cells with a key in one map only.
  std::uint64_t common = 0;                      ///< Keys in both.
  std::uint64_t common_changed = 0;              ///< Common cells whose content differs.
  std::uint64_t mean_shift_count = 0;            ///< Common cells with points in both: ‖μB − μA‖ taken.
  double mean_shift_sum = 0, mean_shift_max = 0; ///< [m]
  std::uint64_t gaussian_both = 0;               ///< Common cells with a Gaussian in both maps.
  std::uint64_t gaussian_only_a = 0, gaussian_only_b = 0;  ///< Common cells with a Gaussian in one map only.
  double bhattacharyya_sum = 0, bhattacharyya_max = 0;     ///< Bhattacharyya distance over gaussian_both.
  double log_odds_change_sum = 0;                ///< Σ (lB − lA) over common cells.
  double log_odds_abs_change_sum = 0;            ///< Σ |lB − lA| over common cells.
  std::uint64_t became_occupied = 0, became_free = 0;  ///< Common cells whose sign of log-odds flipped.
  std::array<std::uint64_t, 3> points_a{}, points_b{};  ///< Points per class (S, E, D) over all cells.
  /// A's content that B lacks: Σ over A's cells of max(0, A's class points − B's) (B's = 0 where B
  /// has no such cell). For a baseline A and a static map B: the semi-static and dynamic content removed.
  std::array<std::uint64_t, 3> missing_in_b{};
  std::array<std::uint64_t, 3> missing_in_a{};   ///< The same with A and B swapped: content B added.

  void add(const DiffCounts& other);
  bool identical() const { return only_a == 0 && only_b == 0 && common_changed == 0; }
  /// missing_in_b[k] / points_a[k] (0 when A has no points of class k).
  double share_missing_in_b(int k) const;
  double share_missing_in_a(int k) const;
};

struct SubmapDiff {
  TileKey key;
  bool in_a = false, in_b = false;
  DiffCounts counts;
};

struct DiffResult {
  std::string path_a, path_b;
  std::string classes_a, classes_b;              ///< δm of each map.
  std::vector<std::string> warnings;             ///< Metadata differences that do not block the diff.
  std::vector<SubmapDiff> submaps;               ///< Sorted by tile key; tiles of either map.
  DiffCounts total;
  std::uint64_t points_written = 0;              ///< Differing cells written to the point output.
  bool identical() const { return total.identical(); }
};

/// Throws InputError (see the top of this file) unless A and B share voxel size, tiling and frame;
/// returns the warnings for lesser differences. The paths only name the maps in messages.
std::vector<std::string> check_comparable(const ArchiveMetadata& a, const ArchiveMetadata& b, const DiffConfig& config = {},
                                          const std::string& path_a = "A", const std::string& path_b = "B");

/// The fields of the differing-cells point output: x y z (world mean of A's cell, of B's for cells
/// only in B [m]), red green blue (kind colour, render_palette.h), kind (1 only in A, 2 only in B,
/// 3 changed), dynamic_class (dominant class of A's cell, of B's if only in B; 255 none), n_a, n_b,
/// log_odds_a, log_odds_b, mean_shift [m] (0 unless both cells have points), bhattacharyya (−1
/// unless both have a Gaussian).
std::vector<PointField> diff_point_fields();

/// Compares two archives. `differing`, if given, receives one point per differing cell (fields:
/// diff_point_fields()) and is finished.
DiffResult diff_archives(const std::string& path_a, const std::string& path_b, const DiffConfig& config = {},
                         PointSink* differing = nullptr);

/// Bhattacharyya distance between N(μa, Σa) and N(μb, Σb) (any common frame):
/// ⅛ Δᵀ Σ⁻¹ Δ + ½ ln(det Σ / √(det Σa det Σb)), Σ = (Σa + Σb) / 2. Symmetric, 0 for equal Gaussians.
double bhattacharyya_distance(const Eigen::Vector3d& mean_a, const Eigen::Matrix3d& cov_a,
                              const Eigen::Vector3d& mean_b, const Eigen::Matrix3d& cov_b);

std::string diff_to_text(const DiffResult& result);
std::string diff_to_json(const DiffResult& result);

}  // namespace steadymap
