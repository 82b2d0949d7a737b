#pragma once
// The --config file of `steadymap localize`: YAML with a `localizer:` section for NdtMclConfig
// (keys nested as in the struct, e.g. localizer: {motion: {x: {trans_coeff: 0.1}}}), a `quality:`
// section for LocalizeQualityConfig and optionally the sections of how scans are prepared
// (ScanConfig: partition, auto_labels, ground, cluster, tracker, build.deskew), with the same keys
// as the build's config file. Unknown keys and keys given twice are errors.
#include <cstddef>
#include <string>

#include "steadymap/localizer/ndt_mcl_config.h"
#include "steadymap/pipeline/scan_config.h"

namespace steadymap {

/// Whether the traversal belongs to the map (section `quality:`): the localize job reports both
/// measures, and --strict fails on either (LocalizeSummary::failure).
struct LocalizeQualityConfig {
  /// A position of the traversal (a RobotCar traversal's INS, a KITTI or PCD source's poses, else
  /// the odometry; in the map's world frame, through its georeference) is on the map when its xy
  /// distance to the xy extent of a submap that holds cells is at most this [m].
  double on_map_margin = 30.0;
  /// --strict fails before localising when a smaller share of the positions at the scans is on the
  /// map [1]: another world, or a traversal whose UTM origin is kilometres from the map's.
  double min_on_map_share = 0.5;
  /// A scan point (of the method's points, at the estimate) is within the gate of a map Gaussian
  /// (μ, Σ) of its cell or a face neighbour when (p − μ)ᵀ (Σ + point_tolerance²·I)⁻¹ (p − μ) is below
  /// point_max_mahalanobis [1] (9: 3σ); point_tolerance [m] lets an estimate a few centimetres off
  /// still match the thin Gaussians of walls. Points matched only by flat map cells (ground, roofs)
  /// match at any xy offset and are left out; the match fraction of a scan is the share of the
  /// others that match (match_points in ndt_map_view.h).
  double point_max_mahalanobis = 9.0;
  double point_tolerance = 0.1;
  /// Points per scan tested, evenly subsampled (0: all).
  std::size_t max_points = 2000;
  /// --strict fails when the median over the scans from the first tracking one on of the match
  /// fraction is below this [1]. Measured (CONVENTIONS §4.1, tiny and demo worlds, both localizer
  /// profiles): same-world runs that localised 0.55–0.84, other-world runs 0.15–0.24.
  double min_match_fraction = 0.4;
};

/// A --config file of localize, over the defaults.
struct LocalizeConfig {
  NdtMclConfig mcl;
  LocalizeQualityConfig quality;
  ScanConfig scans;  ///< How scans are read and filtered: as the map's build prepared them.
};
/// Reads the YAML file: sections `localizer` and `quality` (see the keys in localize_config.cc) and
/// those of ScanConfig. Throws InputError naming the file and the key.
LocalizeConfig load_localize_config(const std::string& path);
/// Parses YAML text as load_localize_config does; `source` names it in errors.
LocalizeConfig parse_localize_config(const std::string& yaml_text, const std::string& source);
/// The configuration as commented YAML: every key with its doc and unit. parse_localize_config
/// reads it back.
std::string dump_localize_config_yaml(const LocalizeConfig& config);

}  // namespace steadymap
