#include "steadymap/pipeline/config_dump.h"

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "steadymap/formats/error.h"

namespace steadymap {

extern const char* const kBuildDefaultYaml;  // generated from pipeline/config/build_default.yaml

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}
std::string num(std::size_t v) { return std::to_string(v); }
std::string num(std::uint32_t v) { return std::to_string(v); }
std::string num(int v) { return std::to_string(v); }
std::string flag(bool v) { return v ? "true" : "false"; }

/// Lines of one YAML map level: "key: value  # comment", aligned.
class Section {
 public:
  explicit Section(int indent) : indent_(indent) {}
  Section& key(const std::string& name, const std::string& value, const std::string& comment = "") {
    lines_.push_back({name + ": " + value, comment});
    return *this;
  }
  Section& open(const std::string& name, const std::string& comment = "") {
    lines_.push_back({name + ":", comment});
    return *this;
  }
  void add(const Section& nested) {
    for (const auto& l : nested.lines_) lines_.push_back({std::string(nested.indent_ - indent_, ' ') + l.first, l.second});
  }
  std::string text() const {
    std::ostringstream out;
    for (const auto& [body, comment] : lines_) {
      std::string line = std::string(indent_, ' ') + body;
      if (!comment.empty()) line += std::string(line.size() < 44 ? 44 - line.size() : 1, ' ') + "# " + comment;
      out << line << "\n";
    }
    return out.str();
  }

 private:
  int indent_;
  std::vector<std::pair<std::string, std::string>> lines_;
};

Section axis(const MotionAxisNoise& a, int indent) {
  Section s(indent);
  s.key("trans_coeff", num(a.trans_coeff), "sigma per metre travelled [m/m for x, y; rad/m for yaw]")
      .key("yaw_coeff", num(a.yaw_coeff), "sigma per radian turned [m/rad for x, y; rad/rad for yaw]")
      .key("offset", num(a.offset), "sigma added at every prediction [m or rad]");
  return s;
}

}  // namespace

std::string localize_config_to_commented_yaml(const NdtMclConfig& c) {
  Section root(0);
  root.open("localizer", "NdtMclConfig (localizer/include/steadymap/localizer/ndt_mcl_config.h)");
  Section l(2);
  l.key("num_particles", num(c.num_particles), "particles while tracking")
      .key("search_particles", num(c.search_particles), "particles of a uniform initialisation (a search)")
      .key("seed", std::to_string(c.seed), "seed of every random stream")
      .key("num_threads", num(c.num_threads), "scoring threads; results do not depend on it");
  l.open("motion", "odometry noise, per axis of the vehicle frame");
  Section motion(4);
  for (const auto& [name, a] : {std::pair<const char*, const MotionAxisNoise*>{"x", &c.motion.x}, {"y", &c.motion.y}, {"yaw", &c.motion.yaw}}) {
    motion.open(name);
    motion.add(axis(*a, 6));
  }
  motion.key("gap_translation", num(c.motion.gap_translation), "a longer increment is reported as an odometry gap [m]");
  l.add(motion);
  const MeasurementConfig& m = c.measurement;
  l.open("measurement", "the scan-to-map score");
  Section ms(4);
  ms.key("model", m.model == ScoreModel::kD2dNdtMcl ? "d2d" : "loglik", "d2d (NDT-MCL's D2D score) or loglik (normalised log-likelihood)")
      .key("neighbours", m.neighbours == MapNeighbours::kContaining ? "containing" : "faces", "map cells per scan cell: containing or faces")
      .key("d2", num(m.d2), "width of the D2D term exp(-d2*l/2)")
      .key("d3", num(m.d3), "constant per matched pair in the D2D score")
      .key("d4", num(m.d4), "weight of the Gaussian term in the D2D score")
      .key("loglik_scale", num(m.loglik_scale), "beta of loglik: effective number of independent cells")
      .key("loglik_max_mahalanobis", num(m.loglik_max_mahalanobis), "l_max of loglik (squared Mahalanobis cap)")
      .key("inlier_mahalanobis", num(m.inlier_mahalanobis), "a pair with l below this is an inlier (match fraction)")
      .key("scan_min_points", num(m.scan_min_points), "scan cells with fewer points get no Gaussian")
      .key("scan_min_eigen_ratio", num(m.scan_min_eigen_ratio), "eigenvalue floor ratio of scan cell covariances")
      .key("max_scan_cells", num(m.max_scan_cells), "subsample the scan NDT to at most this many cells (0: all)")
      .key("coarse_until_converged", flag(m.coarse_until_converged), "score on the coarse map level while searching")
      .key("coarse_min_position_std", num(m.coarse_min_position_std), "... while the cloud's position spread exceeds this [m]")
      .key("shared_rotation_max_yaw_std", num(m.shared_rotation_max_yaw_std), "rotation shared by particles below this yaw spread [rad]");
  l.add(ms);
  l.open("resampling");
  Section rs(4);
  rs.key("ess_fraction", num(c.resampling.ess_fraction), "resample when ESS < ess_fraction * N");
  l.add(rs);
  const RougheningConfig& r = c.roughening;
  l.open("roughening", "jitter after resampling");
  Section ro(4);
  ro.key("enabled", flag(r.enabled))
      .key("xy_fraction", num(r.xy_fraction), "of the cloud's largest xy standard deviation")
      .key("xy_min", num(r.xy_min), "[m]")
      .key("xy_max", num(r.xy_max), "[m]")
      .key("yaw_fraction", num(r.yaw_fraction), "of the cloud's yaw standard deviation")
      .key("yaw_min", num(r.yaw_min), "[rad]")
      .key("yaw_max", num(r.yaw_max), "[rad]");
  l.add(ro);
  const StatusConfig& s = c.status;
  l.open("status", "the status state machine");
  Section st(4);
  st.key("converged_position_std", num(s.converged_position_std), "sqrt(lambda_max) of the xy covariance below this: converged [m]")
      .key("converged_yaw_std", num(s.converged_yaw_std), "yaw standard deviation below this: converged [rad]")
      .key("min_match_fraction", num(s.min_match_fraction), "an update matching less is bad")
      .key("accept_match_fraction", num(s.accept_match_fraction), "a search's pose is accepted at this match")
      .key("relative_match_fraction", num(s.relative_match_fraction), "of the recent match level: below is bad")
      .key("match_level_updates", num(s.match_level_updates), "updates the match level is averaged over")
      .key("lost_after_bad_updates", num(s.lost_after_bad_updates), "consecutive bad updates while tracking: lost")
      .key("recovered_after_good_updates", num(s.recovered_after_good_updates), "consecutive accepted updates while lost: tracking")
      .key("max_initialising_updates", num(s.max_initialising_updates), "not converged after this many updates: lost")
      .key("recovery_fraction", num(s.recovery_fraction), "share of particles re-seeded while lost")
      .key("recovery_interval", num(s.recovery_interval), "updates of search before a re-seeding")
      .key("recovery_radius_initial", num(s.recovery_radius_initial), "[m]")
      .key("recovery_yaw_initial", num(s.recovery_yaw_initial), "half width of the re-seeded yaw interval, first round [rad]")
      .key("recovery_radius_growth", num(s.recovery_radius_growth), "factor per round")
      .key("recovery_radius_max", num(s.recovery_radius_max), "[m]");
  l.add(st);
  const RefinementConfig& f = c.refinement;
  l.open("refinement", "the local refinement of the estimate against the scan");
  Section rf(4);
  rf.key("enabled", flag(f.enabled))
      .key("max_iterations", num(f.max_iterations))
      .key("min_step_xy", num(f.min_step_xy), "stop when a step moves less than this [m] ...")
      .key("min_step_yaw", num(f.min_step_yaw), "... and turns less than this [rad]")
      .key("max_correction_xy", num(f.max_correction_xy), "largest accepted distance from the mean [m]")
      .key("max_correction_yaw", num(f.max_correction_yaw), "largest accepted yaw change [rad]")
      .key("prior_std_z", num(f.prior_std_z), "[m]")
      .key("max_correction_z", num(f.max_correction_z), "[m]")
      .key("ground_height_while_lost", flag(f.ground_height_while_lost), "follow the ground's height while lost")
      .key("ground_search_z", num(f.ground_search_z), "[m]")
      .key("prior_min_std_xy", num(f.prior_min_std_xy), "added to the cloud's xy spread in the prior [m]")
      .key("prior_min_std_yaw", num(f.prior_min_std_yaw), "added to the cloud's yaw spread in the prior [rad]")
      .key("max_mahalanobis", num(f.max_mahalanobis), "a point whose best pair has a larger l is left out")
      .key("scan_merge_factor", num(f.scan_merge_factor), "scan points merged per axis for the fit")
      .key("max_points", num(f.max_points), "evenly subsampled to at most this many means (0: all)")
      .key("shift_particles", flag(f.shift_particles), "move the cloud onto the refined pose")
      .key("scan_min_points", num(f.scan_min_points), "points per merged cell for a mean");
  l.add(rf);
  l.open("map", "the lazy map view");
  Section mv(4);
  mv.key("load_radius", num(c.map.load_radius), "submaps within this xy distance of the particles are loaded [m]")
      .key("max_cached_submaps", num(c.map.max_cached_submaps), "at most this many submaps in memory")
      .key("coarse_factor", num(c.map.coarse_factor), "cells per axis merged into a coarse cell");
  l.add(mv);
  root.add(l);
  return "# steadymap localize --config: every key of the localizer section with its default (a file needs only\n"
         "# the keys it changes). The mapper's partition sections may follow (see `config dump build`).\n" +
         root.text();
}

std::string build_config_defaults_yaml() { return kBuildDefaultYaml; }

}  // namespace steadymap
