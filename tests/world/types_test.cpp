#include "world/types.hpp"

#include <gtest/gtest.h>

namespace simrip {
namespace {

TEST(ObjectIdTest, FormatsAndParsesRoundTrip) {
  EXPECT_EQ(FormatObjectId(7), "o7");
  EXPECT_EQ(ParseObjectId("o7"), 7u);
  EXPECT_EQ(ParseObjectId(FormatObjectId(4000000000u)), 4000000000u);
}

TEST(ObjectIdTest, RejectsMalformedIds) {
  for (const char* bad : {"", "o", "7", "x7", "o7x", "o-1", "o+1", "o 1", "O7", "o99999999999"}) {
    EXPECT_FALSE(ParseObjectId(bad).has_value()) << bad;
  }
}

TEST(ShapeTest, NamesRoundTrip) {
  EXPECT_EQ(ParseShape(ShapeName(Shape::kBlock)), Shape::kBlock);
  EXPECT_EQ(ParseShape(ShapeName(Shape::kBall)), Shape::kBall);
  EXPECT_FALSE(ParseShape("cube").has_value());
}

TEST(StatusTest, NamesMatchTheApi) {
  EXPECT_EQ(StatusName(ObjectStatus::kOutOfView), "out_of_view");
  EXPECT_EQ(StatusName(ObjectStatus::kGone), "gone");
}

}  // namespace
}  // namespace simrip
