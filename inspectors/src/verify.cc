#include "steadymap/inspectors/verify.h"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/io/archive_check.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

std::string key_text(const CellKey& k) {
  return std::to_string(k.x) + ", " + std::to_string(k.y) + ", " + std::to_string(k.z);
}

std::string vec_text(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

/// Collects problems: all counted, the first max_listed_problems kept.
struct Problems {
  VerifyReport* report;
  std::size_t max_listed;
  void add(const std::string& where, const std::string& what) {
    ++report->problem_count;
    if (report->problems.size() < max_listed) report->problems.push_back({where, what});
  }
  /// An InputError's message without its leading "<file>: ".
  void add_error(const std::string& where, const InputError& e) {
    std::string what = e.what();
    const std::string prefix = report->path + ": ";
    if (what.compare(0, prefix.size(), prefix) == 0) what.erase(0, prefix.size());
    add(where, what);
  }
};

/// The index: sorted keys, the tiling's bounds, and one group per entry (no group without one).
void check_index(const ArchiveReader& reader, const std::vector<std::string>& objects, Problems* p) {
  const std::vector<SubmapInfo>& index = reader.index();
  const Tiling& tiling = reader.metadata().tiling;
  const std::set<std::string> present(objects.begin(), objects.end());
  std::set<std::string> listed;
  for (std::size_t i = 0; i < index.size(); ++i) {
    const SubmapInfo& s = index[i];
    const std::string row = "/index row " + std::to_string(i) + " (tile " + key_text(s.key) + ")";
    if (i > 0 && !(index[i - 1].key < s.key)) p->add(row, "tile keys are not sorted in increasing order");
    if (s.bounds_min != tiling.tile_min(s.key) || s.bounds_max != tiling.tile_max(s.key)) {
      p->add(row, "expected bounds " + vec_text(tiling.tile_min(s.key)) + " - " + vec_text(tiling.tile_max(s.key)) +
                      " from the tiling, found " + vec_text(s.bounds_min) + " - " + vec_text(s.bounds_max));
    }
    const std::string group = "/submaps/" + submap_group_name(s.key);
    listed.insert(group);
    if (!present.count(group)) p->add(row, "its group " + group + " is missing");
  }
  for (const std::string& o : objects) {
    const bool submap_group = o.rfind("/submaps/", 0) == 0 && o.find('/', 9) == std::string::npos;
    if (submap_group && !listed.count(o)) p->add(o, "a submap group that the index does not list");
  }
}

/// What the builder guarantees of one cell (mapper/src/ndt_om_scan.cc, ndt_om_builder.cc): a cell
/// without points has zero statistics; a point counts in n and, when its class is known, in its
/// class (only classes of δm are fused), so Σ class_points ≤ n; the mean lies in the cell.
void check_cell(const std::string& where, const NdtCell& c, const ArchiveMetadata& m, const VerifyConfig& config, Problems* p) {
  const Eigen::Vector3d mean = c.mean_vector();
  const Eigen::Matrix3d scatter = c.scatter_matrix();
  if (!mean.allFinite() || !scatter.allFinite() || !std::isfinite(c.log_odds)) return p->add(where, "a non-finite mean, scatter or log-odds");
  if (std::abs(c.log_odds) > m.occupancy.clamp * (1 + 1e-6)) {
    p->add(where, "log-odds " + std::to_string(c.log_odds) + " beyond the clamp ±" + std::to_string(m.occupancy.clamp));
  }
  std::uint64_t class_sum = 0;
  for (int k = 0; k < kNumDynamicClasses; ++k) {
    class_sum += c.class_points[k];
    if (c.class_points[k] > 0 && !m.map_classes.contains(static_cast<DynamicClass>(k))) {
      p->add(where, std::to_string(c.class_points[k]) + " points of class " + std::string(1, "SED"[k]) +
                        ", which is not in the map's classes " + m.map_classes.to_string());
    }
  }
  if (class_sum > c.n) p->add(where, "class points sum to " + std::to_string(class_sum) + ", more than n = " + std::to_string(c.n));
  if (c.n == 0) {
    if (!mean.isZero(0) || !scatter.isZero(0)) p->add(where, "n = 0 but a non-zero mean or scatter");
    return;
  }
  if (mean.cwiseAbs().maxCoeff() > m.voxel_size / 2 + config.mean_tolerance_m) {
    p->add(where, "mean offset " + vec_text(mean) + " outside the cell (|offset| <= voxel_size / 2 = " + std::to_string(m.voxel_size / 2) + ")");
  }
  if (c.n >= std::max<std::uint32_t>(m.gaussian.min_points, 2)) {
    const double scale = scatter.cwiseAbs().maxCoeff();
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter, Eigen::EigenvaluesOnly).eigenvalues()[0];
    if (lambda_min < -config.psd_tolerance * scale) {
      p->add(where, "scatter not positive semi-definite: smallest eigenvalue " + std::to_string(lambda_min) + " m^2");
    }
  }
}

void check_submap(const Submap& s, const ArchiveMetadata& m, const VerifyConfig& config, Problems* p) {
  const std::string group = "/submaps/" + submap_group_name(s.key);
  for (std::size_t j = 0; j < s.keys.size(); ++j) {
    const CellKey& k = s.keys[j];
    const std::string where = group + " row " + std::to_string(j) + " (cell " + key_text(k) + ")";
    if (j > 0 && !(s.keys[j - 1] < k)) p->add(where, "cell keys are not sorted and unique (previous: " + key_text(s.keys[j - 1]) + ")");
    const TileKey tile = m.tiling.tile_of_cell(k, m.voxel_size);
    if (tile != s.key) p->add(where, "the cell's centre lies in tile " + key_text(tile) + ", outside its submap");
    check_cell(where, s.cells[j], m, config, p);
  }
}

/// Every object read (checksums) and format 2's layout rules.
std::vector<std::string> check_structure(const std::string& path, VerifyReport* r, Problems* p) {
  try {
    ArchiveWalk walk = walk_archive(path);
    r->objects = walk.objects.size();
    r->datasets_read = walk.datasets_read;
    r->attributes_read = walk.attributes_read;
    for (const ArchiveIssue& issue : walk.issues) p->add(issue.where, issue.what);
    return walk.objects;
  } catch (const InputError& e) {
    p->add_error("/", e);
    return {};
  }
}

}  // namespace

VerifyReport verify_archive(const std::string& path, const VerifyConfig& config) {
  VerifyReport r;
  r.path = path;
  Problems p{&r, config.max_listed_problems};
  const ArchiveIdentity id = identify_archive(path);
  r.version_major = id.version_major, r.version_minor = id.version_minor;
  if (id.kind != ArchiveKind::archive) {
    r.status = id.kind == ArchiveKind::damaged ? VerifyStatus::damaged : VerifyStatus::unreadable;
    p.add_error("", InputError(id.message));
    return r;
  }
  const std::vector<std::string> objects = check_structure(path, &r, &p);
  std::optional<ArchiveReader> reader;
  try {
    reader.emplace(path);
  } catch (const InputError& e) {
    p.add_error("/", e);
  }
  if (reader) {
    r.submaps = reader->index().size();
    check_index(*reader, objects, &p);
    for (const SubmapInfo& info : reader->index()) {
      try {
        const Submap s = reader->load_submap(info.key);
        ++r.submaps_checked;
        r.cells_checked += s.keys.size();
        if (info.digest) ++r.digests_checked;
        check_submap(s, reader->metadata(), config, &p);
      } catch (const InputError& e) {
        p.add_error("/submaps/" + submap_group_name(info.key), e);
      }
    }
  }
  r.status = r.problem_count == 0 ? VerifyStatus::clean : VerifyStatus::damaged;
  return r;
}

const char* to_string(VerifyStatus status) {
  switch (status) {
    case VerifyStatus::clean: return "clean";
    case VerifyStatus::damaged: return "damaged";
    case VerifyStatus::unreadable: return "unreadable";
  }
  return "?";
}

std::string verify_to_text(const VerifyReport& r) {
  std::ostringstream out;
  out << r.path << ": " << to_string(r.status);
  if (r.status == VerifyStatus::unreadable || r.version_major == 0) {  // not opened as an archive
    out << " (" << (r.problems.empty() ? std::string("?") : r.problems[0].what) << ")\n";
    return out.str();
  }
  out << ": format " << r.version_major << "." << r.version_minor << ", " << r.submaps << " submaps (" << r.submaps_checked
      << " read), " << r.cells_checked << " cells checked; " << r.objects << " objects, " << r.datasets_read << " datasets and "
      << r.attributes_read << " attributes read; " << r.digests_checked << " submap digests matched";
  if (r.version_major == 1) out << " (format 1 has no metadata checksums and no digests: migrate it)";
  out << "\n";
  if (r.problem_count > 0) out << "  " << r.problem_count << " problem" << (r.problem_count == 1 ? "" : "s") << ":\n";
  for (const VerifyProblem& q : r.problems) out << "  " << (q.where.empty() ? std::string("file") : q.where) << ": " << q.what << "\n";
  if (r.problem_count > r.problems.size()) out << "  ... and " << r.problem_count - r.problems.size() << " more\n";
  return out.str();
}

std::string verify_to_json(const VerifyReport& r) {
  nlohmann::json j;
  j["path"] = r.path;
  j["status"] = to_string(r.status);
  j["exit_code"] = r.exit_code();
  j["format_version"] = {r.version_major, r.version_minor};
  j["submaps"] = r.submaps;
  j["submaps_checked"] = r.submaps_checked;
  j["cells_checked"] = r.cells_checked;
  j["digests_checked"] = r.digests_checked;
  j["objects"] = r.objects;
  j["datasets_read"] = r.datasets_read;
  j["attributes_read"] = r.attributes_read;
  j["problem_count"] = r.problem_count;
  j["problems"] = nlohmann::json::array();
  for (const VerifyProblem& q : r.problems) j["problems"].push_back({{"where", q.where}, {"what", q.what}});
  return j.dump(2);
}

}  // namespace steadymap
