#pragma once
// The one mechanism of every YAML configuration (build, localize, experiment): a config is a table
// of entries {dotted key, field, doc, unit, optional check}. The table reads a YAML mapping over
// the current values (the defaults) and prints the effective values as commented YAML.
//
// Reading refuses, naming the file, the key and its line: a key that is not a name, a key given
// twice (both lines), an unknown key, a section that is not a mapping, a value of the wrong type
// (the expected type and the value found), a non-finite number (unless the entry allows it) and a
// value its check refuses. Structure (names, duplicates, unknown keys) is checked for the whole
// mapping before any value is read.
//
// A template over the YAML node and emitter types (yaml-cpp's YAML::Node and YAML::Emitter), like
// yaml_key.h, so that formats itself does not depend on yaml-cpp: only the modules that read YAML
// (pipeline, experiment) instantiate it.
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/config/yaml_key.h"

namespace steadymap {

/// What is wrong with one value, thrown by an entry's reader; the table adds the file, key and line.
class ConfigValueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A check of a read value: "" when it is fine, otherwise what was expected and what was found.
template <class T>
using ConfigCheck = std::function<std::string(const T&)>;

/// Whether a number entry accepts .nan and .inf.
enum class NonFinite { kRefused, kAllowed };

namespace config_detail {

template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) return "an integer";
  else if constexpr (std::is_integral_v<T>) return "a non-negative integer";
  else if constexpr (std::is_same_v<T, std::vector<std::string>>) return "a list of strings";
  else return "a string";
}

template <class Node>
std::string found(const Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a sequence";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

/// "a", "a or b", "a, b or c".
inline std::string alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

template <class T>
std::string text_of(const T& v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

inline std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

inline std::string at_line(const std::string& key, int line) { return key + " (line " + std::to_string(line) + ")"; }

}  // namespace config_detail

/// Reads `n` as a T; another type throws ConfigValueError naming the expected type and the value
/// found, and so does a non-finite number unless `non_finite` allows it.
template <class T, class Node>
T config_value(const Node& n, NonFinite non_finite = NonFinite::kRefused) {
  T v{};
  try {
    v = n.template as<T>();
  } catch (const std::runtime_error&) {
    throw ConfigValueError("expected " + config_detail::type_name<T>() + ", found " + config_detail::found(n));
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (non_finite == NonFinite::kRefused && !std::isfinite(v))
      throw ConfigValueError("expected a finite number, found " + config_detail::found(n));
  }
  return v;
}

/// Checks for ConfigTable::add.
template <class T>
ConfigCheck<T> positive() {
  return [](const T& v) -> std::string { return v > T(0) ? "" : "expected a positive value, found " + config_detail::text_of(v); };
}
template <class T>
ConfigCheck<T> in_range(T lo, T hi) {
  return [lo, hi](const T& v) -> std::string {
    if (v >= lo && v <= hi) return "";
    return "expected a value in [" + config_detail::text_of(lo) + ", " + config_detail::text_of(hi) + "], found " + config_detail::text_of(v);
  };
}
inline ConfigCheck<std::string> one_of(std::vector<std::string> allowed) {
  return [allowed](const std::string& v) -> std::string {
    for (const std::string& a : allowed)
      if (v == a) return "";
    return "expected " + config_detail::alternatives(allowed) + ", found '" + v + "'";
  };
}
/// Every element of a list one of `allowed`.
inline ConfigCheck<std::vector<std::string>> each_one_of(std::vector<std::string> allowed) {
  return [check = one_of(std::move(allowed))](const std::vector<std::string>& values) -> std::string {
    for (const std::string& v : values)
      if (std::string e = check(v); !e.empty()) return e;
    return "";
  };
}

/// Throws InputError when `mapping` has a key that is not a name or a key given twice (naming
/// both lines). `path` is the mapping's dotted path ("" at the top level), for the messages.
template <class Node>
void require_unique_keys(const Node& mapping, const std::string& file, const std::string& path = "") {
  std::vector<std::string> names;
  for (const auto& kv : mapping) names.push_back(yaml_key_text(kv.first, file));  // every key a name first
  std::map<std::string, int> first_line;
  std::size_t i = 0;
  for (const auto& kv : mapping) {
    const std::string key = config_detail::join(path, names[i++]);
    const int line = kv.first.Mark().line + 1;
    const auto [it, fresh] = first_line.emplace(key, line);
    if (!fresh) {
      throw InputError(located(file, config_detail::at_line(key, line),
                               "key given twice, on lines " + std::to_string(it->second) + " and " + std::to_string(line)));
    }
  }
}

/// One key of a configuration.
template <class Node, class Emitter>
struct ConfigEntry {
  std::string key;   ///< Dotted path from the file's top level, e.g. "map.voxel_size".
  std::string doc;   ///< One line, printed as the key's comment.
  std::string unit;  ///< e.g. "m", "s", "rad"; "" for counts, flags and names.
  std::function<void(const Node&)> read;  ///< Sets the field; throws ConfigValueError (or InputError).
  std::function<void(Emitter&)> write;    ///< Emits the field's value.
};

/// A configuration as a table of entries over the fields of one config object (the table holds
/// pointers to them: the object must outlive it).
template <class Node, class Emitter>
class ConfigTable {
 public:
  using Entry = ConfigEntry<Node, Emitter>;

  /// `unknown_hint` is added to the message of an unknown key, e.g. "see build_default.yaml".
  explicit ConfigTable(std::string unknown_hint = "") : unknown_hint_(std::move(unknown_hint)) {}

  /// A field read as a T (bool, a number, std::string, std::vector<std::string>) and written with
  /// `emitter << *field`. The returned reference is valid until the next add.
  template <class T>
  Entry& add(std::string key, T* field, std::string doc, std::string unit = "", ConfigCheck<T> check = {},
             NonFinite non_finite = NonFinite::kRefused) {
    auto read = [field, check, non_finite](const Node& n) {
      const T v = config_value<T>(n, non_finite);
      if (check) {
        if (std::string e = check(v); !e.empty()) throw ConfigValueError(e);
      }
      *field = v;
    };
    return add_entry({std::move(key), std::move(doc), std::move(unit), read, [field](Emitter& e) { e << *field; }});
  }

  /// A field of an enumeration, given in YAML by one of `names`.
  template <class E>
  Entry& add_choice(std::string key, E* field, std::vector<std::pair<std::string, E>> names, std::string doc) {
    auto read = [field, names](const Node& n) {
      const std::string v = config_value<std::string>(n);
      std::vector<std::string> known;
      for (const auto& [name, value] : names) {
        if (v == name) {
          *field = value;
          return;
        }
        known.push_back(name);
      }
      throw ConfigValueError("expected " + config_detail::alternatives(known) + ", found '" + v + "'");
    };
    auto write = [field, names](Emitter& e) {
      for (const auto& [name, value] : names)
        if (*field == value) e << name;
    };
    return add_entry({std::move(key), std::move(doc), "", read, write});
  }

  Entry& add_entry(Entry entry) {
    entries_.push_back(std::move(entry));
    return entries_.back();
  }

  /// A comment printed after the section's key in dump().
  void set_section_doc(const std::string& section, std::string doc) { section_docs_[section] = std::move(doc); }

  const std::vector<Entry>& entries() const { return entries_; }

  /// Reads `mapping`, the node at dotted path `path` ("" for the file's top level), over the
  /// current values; keys absent from it keep them. Throws InputError naming `file`.
  void read(const Node& mapping, const std::string& file, const std::string& path = "") const {
    std::vector<Leaf> leaves;
    collect(mapping, path, file, &leaves);
    for (const Leaf& leaf : leaves) {
      const std::string where = config_detail::at_line(leaf.key, leaf.line);
      try {
        leaf.entry->read(leaf.value);
      } catch (const ConfigValueError& e) {
        throw InputError(located(file, where, e.what()));
      } catch (const InputError& e) {
        throw InputError(located(file, where, e.what()));
      } catch (const std::runtime_error& e) {
        throw InputError(located(file, where, std::string("bad value: ") + e.what()));
      }
    }
  }

  /// The current values as YAML nested by the dotted keys, each key commented with its doc and unit,
  /// after `header` (printed as comment lines). read() accepts it.
  std::string dump(const std::string& header = "") const {
    std::string out;
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) out += line.empty() ? "#\n" : "# " + line + "\n";
    std::vector<std::string> open;  // the sections of the last entry
    std::set<std::string> closed;
    for (const Entry& e : entries_) {
      const std::vector<std::string> parts = split(e.key);
      std::size_t common = 0;
      while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
      for (std::size_t i = common; i < open.size(); ++i) closed.insert(prefix(open, i + 1));
      open.resize(common);
      for (std::size_t i = common; i + 1 < parts.size(); ++i) {
        open.push_back(parts[i]);
        const std::string section = prefix(open, open.size());
        if (closed.count(section)) throw std::logic_error("config table: the keys of section " + section + " are not contiguous");
        const auto doc = section_docs_.find(section);
        out += commented(std::string(2 * i, ' ') + parts[i] + ":", doc == section_docs_.end() ? "" : doc->second);
      }
      out += leaf_text(e, parts.back(), 2 * (parts.size() - 1));
    }
    return out;
  }

 private:
  struct Leaf {
    const Entry* entry;
    std::string key;
    int line;
    Node value;
  };

  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  bool is_section(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key.size() > key.size() && e.key.compare(0, key.size() + 1, key + ".") == 0) return true;
    return false;
  }

  void collect(const Node& mapping, const std::string& path, const std::string& file, std::vector<Leaf>* leaves) const {
    require_unique_keys(mapping, file, path);
    for (const auto& kv : mapping) {
      const std::string key = config_detail::join(path, yaml_key_text(kv.first, file));
      const int line = kv.first.Mark().line + 1;
      const std::string where = config_detail::at_line(key, line);
      if (const Entry* e = find(key)) {
        leaves->push_back({e, key, line, kv.second});
      } else if (!is_section(key)) {
        throw InputError(located(file, where, unknown_hint_.empty() ? "unknown key" : "unknown key (" + unknown_hint_ + ")"));
      } else if (!kv.second.IsMap()) {
        throw InputError(located(file, where, "expected a map of keys, found " + config_detail::found(kv.second)));
      } else {
        collect(kv.second, key, file, leaves);
      }
    }
  }

  static std::vector<std::string> split(const std::string& key) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) parts.push_back(key.substr(start, dot - start));
    parts.push_back(key.substr(start));
    return parts;
  }
  static std::string prefix(const std::vector<std::string>& parts, std::size_t n) {
    std::string out;
    for (std::size_t i = 0; i < n; ++i) out = config_detail::join(out, parts[i]);
    return out;
  }
  static std::string commented(const std::string& text, const std::string& comment) {
    if (comment.empty()) return text + "\n";
    constexpr std::size_t kColumn = 36;
    return text + std::string(text.size() + 2 < kColumn ? kColumn - text.size() : 2, ' ') + "# " + comment + "\n";
  }
  static std::string leaf_text(const Entry& e, const std::string& name, std::size_t indent) {
    Emitter emitter;
    emitter.SetDoublePrecision(15);  // 0.6, not 0.59999999999999998 (as mapper_config_to_yaml)
    e.write(emitter);
    const std::string value = emitter.c_str();
    const std::string comment = e.unit.empty() ? e.doc : e.doc + (e.doc.empty() ? "[" : " [") + e.unit + "]";
    const std::string pad(indent, ' ');
    const bool block = value.find('\n') != std::string::npos || value.rfind("- ", 0) == 0;
    if (!block) return commented(pad + name + ": " + value, comment);
    std::string out = commented(pad + name + ":", comment);  // a block sequence: on the next lines
    std::istringstream lines(value);
    for (std::string line; std::getline(lines, line);) out += pad + "  " + line + "\n";
    return out;
  }

  std::string unknown_hint_;
  std::vector<Entry> entries_;
  std::map<std::string, std::string> section_docs_;
};

}  // namespace steadymap
