// The experiment's data set index, <data_dir>/preset.json (dataset_index.h).
#include "steadymap/experiment/dataset_index.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/converters/source.h"
#include "steadymap/formats/config/config_file.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/output_guard.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

/// What a JSON value is, for "found ..." in messages.
std::string found(const nlohmann::json& v) {
  const std::string text = v.dump();
  return std::string(v.type_name()) + " " + quote_input(text, 60);
}

constexpr int kMaxDays = 1000000;  ///< |day| at most (a bound that keeps days_between an int).

[[noreturn]] void refuse_entry(const std::string& index, std::size_t i, const std::string& why) {
  throw InputError(located(index, "traversals[" + std::to_string(i) + "]", why));
}

/// One entry of "traversals", read with the messages of dataset_index.h.
class EntryReader {
 public:
  EntryReader(const std::string& index, const std::string& data_dir, std::size_t i, const nlohmann::json& entry)
      : index_(index), data_dir_(data_dir), i_(i), entry_(entry) {}

  [[noreturn]] void refuse(const std::string& why) const { refuse_entry(index_, i_, why); }

  bool has(const char* key) const { return entry_.contains(key); }

  std::string text(const char* key) const {
    const nlohmann::json& v = entry_.at(key);
    if (!v.is_string() || v.get<std::string>().empty()) refuse(std::string(key) + ": expected a non-empty string, found " + found(v));
    return v.get<std::string>();
  }

  /// A path of the entry (relative to the data set folder), which must exist as a file or folder.
  std::string file(const char* key, bool folder) const {
    const std::string path = (fs::path(data_dir_) / text(key)).string();
    std::error_code ec;
    if (folder ? !fs::is_directory(path, ec) : !fs::is_regular_file(path, ec))
      refuse(std::string(key) + ": expected " + (folder ? "a folder" : "a file") + ", found none at " + path);
    return path;
  }

  TraversalEntry read() const {
    if (!entry_.is_object()) refuse("expected an object {name, day, mapping, ...}, found " + found(entry_));
    for (const char* key : {"name", "day", "mapping"}) {
      if (!has(key)) refuse(std::string("expected the key '") + key + "' (required: name, day, mapping)");
    }
    TraversalEntry e;
    // The name becomes part of output paths (maps, scores, ground truths) and job ids.
    e.name = safe_name_component(text("name"), index_ + ": traversals[" + std::to_string(i_) + "].name");
    const nlohmann::json& day = entry_.at("day");
    if (!day.is_number_integer() || day.get<double>() < -kMaxDays || day.get<double>() > kMaxDays)
      refuse("day: expected a whole number of days in [-" + std::to_string(kMaxDays) + ", " + std::to_string(kMaxDays) + "], found " + found(day));
    e.day = day.get<int>();
    const nlohmann::json& mapping = entry_.at("mapping");
    if (!mapping.is_boolean()) refuse("mapping: expected true or false, found " + found(mapping));
    e.mapping = mapping.get<bool>();
    e.path = (fs::path(data_dir_) / (has("path") ? text("path") : e.name)).string();
    std::error_code ec;
    if (!fs::is_directory(e.path, ec) && !fs::is_regular_file(e.path, ec)) refuse("'" + e.name + "': no folder (or bag) " + e.path);
    read_source(&e);
    return e;
  }

 private:
  void read_source(TraversalEntry* e) const {
    e->format_given = has("format");
    if (e->format_given) {
      e->format = text("format");
      if (!find_source_format(e->format)) refuse("format: expected " + source_format_names() + ", found " + quote_input(e->format));
    } else {
      try {
        e->format = detect_source_format(e->path);
      } catch (const InputError& error) {
        refuse(std::string("no \"format\" given and none detected: ") + error.what());
      }
    }
    if (has("poses")) e->poses = file("poses", false);
    if (has("odometry")) e->odometry = file("odometry", false);
    const std::pair<const char*, std::string*> topics[] = {{"topic", &e->cloud_topic}, {"poses_topic", &e->poses_topic}, {"odometry_topic", &e->odometry_topic}};
    for (const auto& [key, value] : topics) {
      if (!has(key)) continue;
      if (e->format != "mcap") refuse(std::string(key) + ": is for mcap traversals (bags); '" + e->name + "' is " + e->format);
      *value = text(key);
    }
    if (e->format == "robotcar") {
      if (!e->poses.empty() || !e->odometry.empty())
        refuse("poses and odometry are for kitti and pcd traversals; '" + e->name + "' is a RobotCar traversal (its poses: the aligned "
               "ground truth, its odometry: gps/ins.csv)");
      const fs::path truth = fs::path(e->path) / "truth" / "poses_velodyne.tum";
      std::error_code ec;
      if (fs::is_regular_file(truth, ec)) e->truth = truth.string();
    }
  }

  const std::string& index_;
  const std::string& data_dir_;
  std::size_t i_;
  const nlohmann::json& entry_;
};

/// A character iterator over a text that counts the newlines it has passed: the line the JSON
/// parser is on.
class LineCountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  LineCountingIterator(const char* at, std::size_t* newlines) : at_(at), newlines_(newlines) {}
  reference operator*() const { return *at_; }
  LineCountingIterator& operator++() {
    *newlines_ += *at_ == '\n';
    ++at_;
    return *this;
  }
  bool operator==(const LineCountingIterator& o) const { return at_ == o.at_; }
  bool operator!=(const LineCountingIterator& o) const { return at_ != o.at_; }

 private:
  const char* at_;
  std::size_t* newlines_;
};

/// Finds the first key given twice in one JSON object (the DOM parser keeps the last silently):
/// its path ("traversals[1].day") and the lines of both.
class RepeatedKeyFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit RepeatedKeyFinder(const std::size_t* newlines) : newlines_(newlines) {}

  bool found() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  std::size_t first_line() const { return first_line_; }
  std::size_t second_line() const { return second_line_; }

  bool null() override { return element_done(); }
  bool boolean(bool) override { return element_done(); }
  bool number_integer(number_integer_t) override { return element_done(); }
  bool number_unsigned(number_unsigned_t) override { return element_done(); }
  bool number_float(number_float_t, const string_t&) override { return element_done(); }
  bool string(string_t&) override { return element_done(); }
  bool binary(binary_t&) override { return element_done(); }
  bool start_object(std::size_t) override { return frames_.push_back(Frame{}), true; }
  bool end_object() override { return frames_.pop_back(), element_done(); }
  bool start_array(std::size_t) override {
    frames_.push_back(Frame{});
    frames_.back().array = true;
    return true;
  }
  bool end_array() override { return frames_.pop_back(), element_done(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

  bool key(string_t& key) override {
    Frame& object = frames_.back();
    object.key = key;
    const std::size_t line = *newlines_ + 1;
    const auto [it, first] = object.lines.emplace(key, line);
    if (first) return true;
    path_ = key_path();
    first_line_ = it->second;
    second_line_ = line;
    return false;  // stop at the first
  }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;                    ///< array: the element being read
    std::string key;                          ///< object: the key being read
    std::map<std::string, std::size_t> lines;  ///< object: each key's line
  };

  bool element_done() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }

  /// The current key of the innermost object, with the keys and indices that lead to it.
  std::string key_path() const {
    std::string path;
    for (const Frame& f : frames_) {
      if (f.array) path += "[" + std::to_string(f.index) + "]";
      else path += (path.empty() ? "" : ".") + f.key;
    }
    return path;
  }

  const std::size_t* newlines_;
  std::vector<Frame> frames_;
  std::string path_;
  std::size_t first_line_ = 0, second_line_ = 0;
};

/// Throws InputError naming the key, its path and both lines when an object of `text` (valid JSON)
/// gives a key twice.
void refuse_repeated_keys(const std::string& path, const std::string& text) {
  std::size_t newlines = 0;
  RepeatedKeyFinder finder(&newlines);
  nlohmann::json::sax_parse(LineCountingIterator(text.data(), &newlines), LineCountingIterator(text.data() + text.size(), &newlines), &finder);
  if (finder.found()) {
    throw InputError(located(path, finder.path() + " (line " + std::to_string(finder.second_line()) + ")",
                             "key given twice, on lines " + std::to_string(finder.first_line()) + " and " + std::to_string(finder.second_line())));
  }
}

}  // namespace

std::vector<TraversalEntry> read_dataset_index(const std::string& data_dir) {
  const std::string path = (fs::path(data_dir) / "preset.json").string();
  if (!fs::exists(path)) {
    throw InputError(located(path, "", "cannot open the data set index (run `steadymap simulate` first, or write one: docs/CONVENTIONS.md §2.3)"));
  }
  const std::string text = read_config_file(path, "data set index");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(located(path, "", std::string("not valid JSON: ") + e.what()));
  }
  refuse_repeated_keys(path, text);
  if (!j.is_object() || !j.contains("traversals") || !j["traversals"].is_array()) throw InputError(located(path, "traversals", "expected an array"));
  std::vector<TraversalEntry> out;
  for (std::size_t i = 0; i < j["traversals"].size(); ++i) {
    out.push_back(EntryReader(path, data_dir, i, j["traversals"][i]).read());
    const TraversalEntry &first = out.front(), &e = out.back();
    if ((e.format == "robotcar") != (first.format == "robotcar")) {
      refuse_entry(path, i, "'" + e.name + "' is " + e.format + ", '" + first.name + "' " + first.format + ": a data set is one world "
                   "frame, that of the first RobotCar traversal's INS or that of the KITTI/PCD poses; put them in separate data sets");
    }
  }
  return out;
}

}  // namespace steadymap
