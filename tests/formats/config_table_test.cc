// The one config-table mechanism (formats/config/config_table.h) over yaml-cpp: the errors every config
// reader relies on (duplicate, unknown, wrong type, non-finite, check) and the commented dump.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "steadymap/formats/config/config_table.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

using Table = ConfigTable<YAML::Node, YAML::Emitter>;

struct Sample {
  double size = 0.6;
  int count = 3;
  bool on = true;
  std::string name = "a b";
  double bound = INFINITY;
  std::vector<std::string> modes{"x"};
};

Table table(Sample& s) {
  Table t("see sample.yaml");
  t.set_section_doc("grid", "the grid");
  t.add("grid.size", &s.size, "cell edge", "m", positive<double>());
  t.add("grid.count", &s.count, "cells per side", "", in_range(1, 10));
  t.add("grid.deep.on", &s.on, "switch");
  t.add("name", &s.name, "a name");
  t.add("bound", &s.bound, "largest range", "m", {}, NonFinite::kAllowed);
  t.add("modes", &s.modes, "modes", "", each_one_of({"x", "y"}));
  return t;
}

Sample read(const std::string& yaml) {
  Sample s;
  table(s).read(YAML::Load(yaml), "sample.yaml");
  return s;
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfigTable, ReadsTheGivenKeysOverTheDefaults) {
  const Sample s = read("grid:\n  count: 7\n  deep: {on: false}\nmodes: [y, x]\n");
  EXPECT_EQ(s.count, 7);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.modes, (std::vector<std::string>{"y", "x"}));
  EXPECT_DOUBLE_EQ(s.size, 0.6);
  EXPECT_EQ(s.name, "a b");
}

TEST(ConfigTable, AKeyGivenTwiceNamesBothLines) {
  EXPECT_EQ(error_of("grid:\n  size: 1\n  count: 2\n  size: 3\n"),
            "sample.yaml: grid.size (line 4): key given twice, on lines 2 and 4");
  EXPECT_EQ(error_of("name: a\ngrid: {}\nname: b\n"), "sample.yaml: name (line 3): key given twice, on lines 1 and 3");
}

TEST(ConfigTable, UnknownKeysNameTheFileTheLineAndTheKey) {
  EXPECT_EQ(error_of("grid:\n  sise: 1\n"), "sample.yaml: grid.sise (line 2): unknown key (see sample.yaml)");
  EXPECT_EQ(error_of("name: a\ncolour: red\n"), "sample.yaml: colour (line 2): unknown key (see sample.yaml)");
  EXPECT_EQ(error_of("grid: 3\n"), "sample.yaml: grid (line 1): expected a map of keys, found '3'");
  EXPECT_EQ(error_of("[a]: 1\n"), "sample.yaml: line 1: expected a key name, found a YAML sequence or mapping as a key");
}

TEST(ConfigTable, AWrongTypeNamesTheExpectedTypeAndTheValueFound) {
  EXPECT_EQ(error_of("grid:\n  size: big\n"), "sample.yaml: grid.size (line 2): expected a number, found 'big'");
  EXPECT_EQ(error_of("grid:\n  count: 2.5\n"), "sample.yaml: grid.count (line 2): expected an integer, found '2.5'");
  EXPECT_EQ(error_of("name: [a]\n"), "sample.yaml: name (line 1): expected a string, found a sequence");
  EXPECT_EQ(error_of("modes: x\n"), "sample.yaml: modes (line 1): expected a list of strings, found 'x'");
  EXPECT_EQ(error_of("grid:\n  deep:\n    on: maybe\n"), "sample.yaml: grid.deep.on (line 3): expected true or false, found 'maybe'");
}

TEST(ConfigTable, NonFiniteNumbersAreRefusedUnlessAllowed) {
  EXPECT_EQ(error_of("grid:\n  size: .nan\n"), "sample.yaml: grid.size (line 2): expected a finite number, found '.nan'");
  EXPECT_EQ(error_of("grid:\n  size: .inf\n"), "sample.yaml: grid.size (line 2): expected a finite number, found '.inf'");
  EXPECT_TRUE(std::isinf(read("bound: .inf\n").bound));
}

TEST(ConfigTable, ChecksNameTheViolatedConstraint) {
  EXPECT_EQ(error_of("grid:\n  size: 0\n"), "sample.yaml: grid.size (line 2): expected a positive value, found 0");
  EXPECT_EQ(error_of("grid:\n  count: 11\n"), "sample.yaml: grid.count (line 2): expected a value in [1, 10], found 11");
  EXPECT_EQ(error_of("modes: [x, z]\n"), "sample.yaml: modes (line 1): expected x or y, found 'z'");
}

TEST(ConfigTable, StructureIsCheckedBeforeAnyValue) {
  // The bad value on line 1 is not read: the unknown key on line 2 is reported.
  EXPECT_EQ(error_of("name: [a]\nnope: 1\n"), "sample.yaml: nope (line 2): unknown key (see sample.yaml)");
}

TEST(ConfigTable, DumpIsCommentedYamlThatReadsBack) {
  Sample s;
  s.size = 0.25;
  s.count = 9;
  s.on = false;
  s.name = "with # hash";
  s.modes = {"y"};
  const std::string text = table(s).dump("a header");
  EXPECT_EQ(text,
            "# a header\n"
            "grid:                               # the grid\n"
            "  size: 0.25                        # cell edge [m]\n"
            "  count: 9                          # cells per side\n"
            "  deep:\n"
            "    on: false                       # switch\n"
            "name: \"with # hash\"                 # a name\n"
            "bound: .inf                         # largest range [m]\n"
            "modes:                              # modes\n"
            "  - y\n");
  Sample back;
  table(back).read(YAML::Load(text), "dump");
  EXPECT_EQ(table(back).dump("a header"), text);
  EXPECT_EQ(back.name, "with # hash");
  // Mutating a copy breaks equality.
  back.count = 8;
  EXPECT_NE(table(back).dump("a header"), text);
}

TEST(ConfigTable, AChoiceReadsAndWritesItsNames) {
  enum class Mode { kFast, kExact };
  Mode m = Mode::kFast;
  Table t;
  t.add_choice("mode", &m, {{"fast", Mode::kFast}, {"exact", Mode::kExact}}, "how");
  t.read(YAML::Load("mode: exact\n"), "c.yaml");
  EXPECT_EQ(m, Mode::kExact);
  EXPECT_EQ(t.dump(), "mode: exact                         # how\n");
  try {
    t.read(YAML::Load("mode: slow\n"), "c.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: mode (line 1): expected fast or exact, found 'slow'");
  }
}

}  // namespace
}  // namespace steadymap
