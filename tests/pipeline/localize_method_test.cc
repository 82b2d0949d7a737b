// The four methods' point filters (localize_method.h), as an embedding program uses them.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/pipeline/localize_method.h"

namespace steadymap {
namespace {

TEST(LocalizeMethod, NamesClassesAndFilters) {
  for (const char* name : {"baseline", "filtered", "static", "combined"}) EXPECT_STREQ(to_string(parse_localize_method(name)), name);
  EXPECT_THROW(parse_localize_method("all"), InputError);
  EXPECT_EQ(kept_classes(LocalizeMethod::kBaseline), ClassSet::all());
  EXPECT_EQ(kept_classes(LocalizeMethod::kFiltered), ClassSet::parse("S,E"));
  EXPECT_EQ(kept_classes(LocalizeMethod::kCombined), ClassSet::static_only());
  EXPECT_TRUE(needs_labels(LocalizeMethod::kStatic));
  EXPECT_TRUE(needs_labels(LocalizeMethod::kFiltered));  // the labelled dynamic filter
  EXPECT_FALSE(needs_labels(LocalizeMethod::kBaseline));
  const PartitionConfig p = partition_for(LocalizeMethod::kFiltered);
  EXPECT_TRUE(p.dynamic_filter);
  EXPECT_FALSE(p.semantic_filter);
}

TEST(LocalizeMethod, BaselineKeepsEveryPointAndStaticNeedsLabels) {
  const std::vector<Eigen::Vector3f> points = {{1, 2, 3}, {4, 5, 6}};
  MethodFilter baseline(LocalizeMethod::kBaseline);
  EXPECT_EQ(&baseline.select(0, points, Eigen::Isometry3d::Identity()), &points);
  MethodFilter semantic(LocalizeMethod::kStatic);
  EXPECT_THROW(semantic.select(0, points, Eigen::Isometry3d::Identity()), InputError);
}

}  // namespace
}  // namespace steadymap
