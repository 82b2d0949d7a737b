#include "steadymap/pipeline/labels.h"

#include <filesystem>

#include "steadymap/converters/semantickitti.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace fs = std::filesystem;

LabelSelection LabelSelection::parse(const std::string& text) {
  LabelSelection s;
  if (text.empty()) return s;
  if (text == "auto") s.kind = Kind::kAuto;
  else if (text == "none") s.kind = Kind::kNone;
  else {
    if (!fs::is_directory(text)) {
      throw InputError(located(text, "", "--labels: expected auto, none or a folder of <stamp>.label files, found no such folder"));
    }
    s.kind = Kind::kDirectory;
    s.dir = text;
  }
  return s;
}

std::string LabelSelection::to_string() const {
  switch (kind) {
    case Kind::kDefault: return "default";
    case Kind::kAuto: return "auto";
    case Kind::kNone: return "none";
    case Kind::kDirectory: return dir;
  }
  return "?";
}

std::string TraversalLabels::label_path(Timestamp stamp) const {
  if (from_source) return source->labels_path(stamp);
  return (fs::path(dir) / (source ? source->label_file_name(stamp) : std::to_string(stamp) + ".label")).string();
}

std::vector<std::uint32_t> TraversalLabels::read(Timestamp stamp, std::size_t point_count) const {
  return from_source ? source->read_scan_labels(stamp, point_count) : read_labels(label_path(stamp), point_count);
}

std::string TraversalLabels::why_incomplete(std::size_t scans, const std::string& need) const {
  if (complete()) return "";
  if (kind == Kind::kNone) return "--labels none gives no labels, and " + need + " (use --labels auto or a folder of label files)";
  std::string list;
  for (const std::string& f : examples) list += (list.empty() ? "" : ", ") + f;
  return need + "; " + std::to_string(missing) + " of " + std::to_string(scans) + " scans have no label file, e.g. " + list;
}

namespace {

std::string auto_description(const AutoLabelConfig& c) {
  return std::string("auto: steadymap's geometric labeller (auto_labels.h): car 10 for ground-standing clusters whose footprint and "
                     "height fit the vehicle priors, ") +
         (c.persons ? "person 30 for standing-person clusters, " : "") + "ground 40, every other point 99";
}

}  // namespace

TraversalLabels resolve_labels(const LabelSelection& selection, const Traversal& traversal, const std::vector<Timestamp>& stamps,
                               const AutoLabelConfig& auto_config) {
  SourceOptions robotcar;
  robotcar.format = "robotcar";
  return resolve_labels(selection, std::shared_ptr<const Source>(open_source(traversal.dir(), robotcar)), stamps, auto_config);
}

TraversalLabels resolve_labels(const LabelSelection& selection, const std::shared_ptr<const Source>& source,
                               const std::vector<Timestamp>& stamps, const AutoLabelConfig& auto_config) {
  using Kind = LabelSelection::Kind;
  TraversalLabels out;
  if (selection.kind == Kind::kNone) {
    out.description = "none (--labels none)";
    return out;
  }
  if (selection.kind == Kind::kAuto) {
    out.kind = TraversalLabels::Kind::kAuto;
    out.description = auto_description(auto_config);
    return out;
  }
  out.kind = TraversalLabels::Kind::kFiles;
  out.source = source;
  out.from_source = selection.kind != Kind::kDirectory;
  out.dir = selection.kind == Kind::kDirectory ? selection.dir : stamps.empty() ? source->dir() : fs::path(out.label_path(stamps.front())).parent_path().string();
  for (Timestamp s : stamps) {
    if (out.from_source ? source->has_labels(s) : fs::is_regular_file(out.label_path(s))) continue;
    if (out.examples.size() < 3) out.examples.push_back(out.label_path(s));
    ++out.missing;
  }
  if (selection.kind == Kind::kDefault && out.missing == stamps.size()) {
    out = TraversalLabels{};  // the default without a single label file: auto
    out.kind = TraversalLabels::Kind::kAuto;
    out.description = auto_description(auto_config) + " (the traversal has no labels)";
    return out;
  }
  const std::string where = source->format() == "pcd" && out.from_source ? "label fields of " + out.dir : out.dir;
  out.description = (selection.kind == Kind::kDirectory ? "--labels " : "the traversal's ") + where + " (" +
                    std::to_string(stamps.size() - out.missing) + " of " + std::to_string(stamps.size()) + " scans)";
  return out;
}

ScanLabels::ScanLabels(const TraversalLabels& labels, const ScanConfig& config) : labels_(labels) {
  if (labels.kind == TraversalLabels::Kind::kAuto) {
    labeller_ = std::make_unique<AutoLabeller>(config.auto_labels, config.partition.dynamic.ground, config.partition.dynamic.cluster);
  }
}

ScanLabels::~ScanLabels() = default;

void ScanLabels::read(Timestamp stamp, std::size_t point_count, const std::vector<Eigen::Vector3f>& points_sensor,
                      const Eigen::Isometry3d& T_world_sensor, std::vector<std::uint32_t>* out) {
  if (labeller_) return labeller_->label(points_sensor, T_world_sensor, out);
  if (labels_.kind == TraversalLabels::Kind::kNone) throw InputError("scan " + std::to_string(stamp) + ": --labels none gives no labels");
  *out = labels_.read(stamp, point_count);
}

}  // namespace steadymap
