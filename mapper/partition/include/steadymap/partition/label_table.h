#pragma once
// The semantic half of the partition f_d (paper §IV): a table from semantic label to dynamic class.
// Labels are SemanticKITTI uint32 values; the semantic id is label & 0xFFFF (the instance id, in the
// upper 16 bits, is ignored). Default: 40–99 static, 10–32 semi-static, 252–259 dynamic, and the ids
// 0 (unlabeled) / 1 (outlier) plus any unlisted id semi-static — see mapper/partition/config/labels_semantickitti.yaml.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "steadymap/formats/core/dynamic_class.h"

namespace steadymap {

class LabelTable {
 public:
  /// Every id is `fill` until ranges are added.
  explicit LabelTable(DynamicClass fill = DynamicClass::kSemiStatic, std::string name = "custom");

  /// The built-in SemanticKITTI table; identical to mapper/partition/config/labels_semantickitti.yaml.
  static LabelTable semantickitti();
  /// Reads a table file (format in labels_semantickitti.yaml). Throws InputError naming the file,
  /// the key and what was wrong (unknown class name, overlapping or inverted range, id > 65535).
  static LabelTable load(const std::string& path);
  /// Parses the YAML text of a table; `source` names it in errors.
  static LabelTable parse(const std::string& yaml_text, const std::string& source);

  /// Class of a raw label (instance bits ignored).
  DynamicClass class_of(std::uint32_t label) const { return table_[label & 0xFFFFu]; }
  /// Movable = not static (semi-static or dynamic label).
  bool movable(std::uint32_t label) const { return class_of(label) != DynamicClass::kStatic; }
  const std::string& name() const { return name_; }

  /// Sets [first, last] (semantic ids, inclusive) to `c`.
  void set_range(std::uint32_t first, std::uint32_t last, DynamicClass c);

 private:
  std::string name_;
  std::vector<DynamicClass> table_;  // 65536 entries
};

/// "static", "semi_static" (or "semi-static"), "dynamic" → class; InputError otherwise.
DynamicClass parse_dynamic_class_name(const std::string& text, const std::string& where);

}  // namespace steadymap
