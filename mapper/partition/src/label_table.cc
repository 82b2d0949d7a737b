#include "steadymap/partition/label_table.h"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

constexpr std::uint32_t kNumIds = 65536;

struct Range {
  std::uint32_t first, last;
  DynamicClass cls;
  std::string key;
};

std::vector<Range> read_ranges(const YAML::Node& root, const char* key, DynamicClass cls, const std::string& source) {
  std::vector<Range> out;
  const YAML::Node list = root[key];
  if (!list) return out;
  if (!list.IsSequence()) throw InputError(located(source, key, "expected a list of [first, last] pairs"));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
    const YAML::Node r = list[i];
    if (!r.IsSequence() || r.size() != 2) throw InputError(located(source, where, "expected [first, last]"));
    long first = 0, last = 0;
    try {
      first = r[0].as<long>();
      last = r[1].as<long>();
    } catch (const YAML::Exception&) {
      throw InputError(located(source, where, "expected two integers"));
    }
    if (first < 0 || last >= static_cast<long>(kNumIds) || first > last) {
      throw InputError(located(source, where, "expected 0 <= first <= last <= 65535, found [" + std::to_string(first) +
                                                  ", " + std::to_string(last) + "]"));
    }
    out.push_back({static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(last), cls, where});
  }
  return out;
}

/// What a node holds, for error messages.
std::string found_text(const YAML::Node& node) {
  if (!node) return "nothing";  // a missing key of a const node: any other query would throw InvalidNode
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

/// root[key] as a scalar string; InputError naming the file and key when it is a list, a map or empty.
std::string scalar_field(const YAML::Node& root, const char* key, const std::string& source, const std::string& expected) {
  const YAML::Node node = root[key];
  if (!node || !node.IsScalar()) throw InputError(located(source, key, "expected " + expected + ", found " + found_text(node)));
  return node.Scalar();
}

/// root[key] as an integer; InputError naming the file and key otherwise (yaml-cpp's conversion
/// exceptions never escape).
long integer_field(const YAML::Node& root, const char* key, const std::string& source, const std::string& expected) {
  const YAML::Node node = root[key];
  try {
    if (node && node.IsScalar()) return node.as<long>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(located(source, key, "expected " + expected + ", found " + found_text(node)));
}

DynamicClass class_field(const YAML::Node& root, const char* key, const std::string& source) {
  if (!root[key]) return DynamicClass::kSemiStatic;
  return parse_dynamic_class_name(scalar_field(root, key, source, "static, semi_static or dynamic"), source + ": " + key);
}

}  // namespace

DynamicClass parse_dynamic_class_name(const std::string& text, const std::string& where) {
  if (text == "static" || text == "S") return DynamicClass::kStatic;
  if (text == "semi_static" || text == "semi-static" || text == "E") return DynamicClass::kSemiStatic;
  if (text == "dynamic" || text == "D") return DynamicClass::kDynamic;
  throw InputError(where + ": expected static, semi_static or dynamic, found " + quote_input(text));
}

LabelTable::LabelTable(DynamicClass fill, std::string name) : name_(std::move(name)), table_(kNumIds, fill) {}

void LabelTable::set_range(std::uint32_t first, std::uint32_t last, DynamicClass c) {
  for (std::uint32_t id = first; id <= last && id < kNumIds; ++id) table_[id] = c;
}

LabelTable LabelTable::semantickitti() {
  // Keep in sync with mapper/partition/config/labels_semantickitti.yaml (a test compares them).
  LabelTable t(DynamicClass::kSemiStatic, "semantickitti");  // "other: semi_static"
  t.set_range(0, 1, DynamicClass::kSemiStatic);                // "unlabelled: semi_static"
  t.set_range(40, 99, DynamicClass::kStatic);
  t.set_range(10, 32, DynamicClass::kSemiStatic);
  t.set_range(252, 259, DynamicClass::kDynamic);
  return t;
}

LabelTable LabelTable::parse(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(located(source, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg));
  }
  if (!root.IsMap() || !root["format"].IsScalar() || root["format"].Scalar() != "steadymap-label-table") {
    throw InputError(located(source, "format", "expected 'format: steadymap-label-table'"));
  }
  if (const long version = integer_field(root, "version", source, "version 1"); version != 1) {
    throw InputError(located(source, "version", "expected version 1, found " + std::to_string(version)));
  }
  const std::string name = root["name"] ? scalar_field(root, "name", source, "a name") : source;
  LabelTable t(class_field(root, "other", source), name);
  t.set_range(0, 1, class_field(root, "unlabelled", source));
  std::vector<Range> ranges;
  for (auto [key, cls] : {std::pair{"static", DynamicClass::kStatic}, std::pair{"semi_static", DynamicClass::kSemiStatic},
                          std::pair{"dynamic", DynamicClass::kDynamic}}) {
    for (Range& r : read_ranges(root, key, cls, source)) ranges.push_back(r);
  }
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (ranges[i].first <= ranges[j].last && ranges[j].first <= ranges[i].last) {
        throw InputError(located(source, ranges[i].key, "overlaps " + ranges[j].key));
      }
    }
    t.set_range(ranges[i].first, ranges[i].last, ranges[i].cls);
  }
  return t;
}

LabelTable LabelTable::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(located(path, "", "cannot open label table"));
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

}  // namespace steadymap
