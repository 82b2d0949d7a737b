// The label → dynamic class table: defaults, the shipped YAML file, and malformed files.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/partition/label_table.h"

namespace steadymap {
namespace {

const std::string kYaml = std::string(STEADYMAP_SOURCE_DIR) + "/mapper/partition/config/labels_semantickitti.yaml";

TEST(LabelTable, SemanticKittiDefaults) {
  const LabelTable t = LabelTable::semantickitti();
  EXPECT_EQ(t.class_of(40), DynamicClass::kStatic);   // road
  EXPECT_EQ(t.class_of(50), DynamicClass::kStatic);   // building
  EXPECT_EQ(t.class_of(99), DynamicClass::kStatic);   // other-object
  EXPECT_EQ(t.class_of(10), DynamicClass::kSemiStatic);  // car
  EXPECT_EQ(t.class_of(32), DynamicClass::kSemiStatic);  // motorcyclist
  EXPECT_EQ(t.class_of(252), DynamicClass::kDynamic);    // moving car
  EXPECT_EQ(t.class_of(259), DynamicClass::kDynamic);
  EXPECT_EQ(t.class_of(0), DynamicClass::kSemiStatic);   // unlabeled: policy default
  EXPECT_EQ(t.class_of(1), DynamicClass::kSemiStatic);   // outlier
  EXPECT_EQ(t.class_of(260), DynamicClass::kSemiStatic); // unlisted
  // The instance id in the upper 16 bits is ignored.
  EXPECT_EQ(t.class_of((7u << 16) | 50u), DynamicClass::kStatic);
  EXPECT_EQ(t.class_of((7u << 16) | 252u), DynamicClass::kDynamic);
  EXPECT_FALSE(t.movable(48));
  EXPECT_TRUE(t.movable(10));
}

TEST(LabelTable, ShippedFileEqualsBuiltInDefault) {
  const LabelTable file = LabelTable::load(kYaml);
  const LabelTable code = LabelTable::semantickitti();
  for (std::uint32_t id = 0; id < 65536; ++id) ASSERT_EQ(file.class_of(id), code.class_of(id)) << "id " << id;
  EXPECT_EQ(file.name(), "semantickitti");
}

TEST(LabelTable, UnlabelledPolicyIsConfigurable) {
  const LabelTable t = LabelTable::parse(
      "format: steadymap-label-table\nversion: 1\nstatic: [[40, 99]]\nunlabelled: static\nother: dynamic\n", "t.yaml");
  EXPECT_EQ(t.class_of(0), DynamicClass::kStatic);
  EXPECT_EQ(t.class_of(1), DynamicClass::kStatic);
  EXPECT_EQ(t.class_of(10), DynamicClass::kDynamic);
  EXPECT_EQ(t.class_of(41), DynamicClass::kStatic);
}

void expect_error(const std::string& yaml, const std::string& fragment) {
  try {
    LabelTable::parse(yaml, "bad.yaml");
    FAIL() << "no error for: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
}

TEST(LabelTable, MalformedFilesNameTheProblem) {
  const std::string head = "format: steadymap-label-table\nversion: 1\n";
  expect_error("format: other\nversion: 1\n", "format");
  expect_error(head + "static: [[40, 99]]\nsemi_static: [[90, 120]]\n", "overlaps");
  expect_error(head + "static: [[99, 40]]\n", "first <= last");
  expect_error(head + "static: [[0, 70000]]\n", "65535");
  expect_error(head + "unlabelled: parked\n", "found 'parked'");
  expect_error(head + "static: [40, 99]\n", "[first, last]");
  expect_error("format: steadymap-label-table\nversion: 2\n", "version");
}

// A scalar that is no integer, or a list or map where a scalar belongs, is an InputError naming the
// file and the key, never a yaml-cpp exception (fuzz findings in tests/fuzz/findings/label_table/).
TEST(LabelTable, WrongValueTypesAreInputErrors) {
  const std::string format = "format: steadymap-label-table\n";
  const std::string head = format + "version: 1\n";
  expect_error(format + "version: x\n", "version");
  expect_error(format + "version: x\n", "found 'x'");
  expect_error(format + "version:\n", "found nothing");
  expect_error(format + "version: 1.5\n", "version");
  expect_error(format + "version: [1]\n", "found a list");
  expect_error("format: [steadymap-label-table]\nversion: 1\n", "format");
  expect_error(head + "name: {a: 1}\n", "name");
  expect_error(head + "other: [static]\n", "other");
  expect_error(head + "unlabelled: {a: b}\n", "unlabelled");
  expect_error(head + "static: [[a, 99]]\n", "two integers");
}

TEST(LabelTable, FuzzFindingsAreInputErrors) {
  const std::string dir = std::string(STEADYMAP_SOURCE_DIR) + "/tests/fuzz/findings/label_table/";
  for (const char* name : {"crash-358c64c62748205970b24112ff521b3092d9e167", "crash-minimal-version-not-int.yaml",
                           "crash-yaml-bad-conversion-version.yaml"}) {
    try {
      LabelTable::load(dir + name);
      ADD_FAILURE() << "no error for " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
    }
  }
}

TEST(LabelTable, MissingFileIsAnError) { EXPECT_THROW(LabelTable::load("/nonexistent/labels.yaml"), InputError); }

}  // namespace
}  // namespace steadymap
