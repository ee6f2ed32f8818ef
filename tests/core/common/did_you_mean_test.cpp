#include "core/common/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::common {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("route", "route"), 0u);
  EXPECT_EQ(edit_distance("rout", "route"), 1u);       // deletion
  EXPECT_EQ(edit_distance("routes", "route"), 1u);     // insertion
  EXPECT_EQ(edit_distance("ruote", "route"), 2u);      // a transposition is two edits (no Damerau)
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3u);   // symmetric
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(ClosestMatch, SuggestsThePlausibleTypo) {
  const std::vector<std::string> keys = {"duration_s", "physics_step_s", "seed", "outputs"};
  EXPECT_EQ(closest_match("duraton_s", keys), "duration_s");
  EXPECT_EQ(closest_match("physic_step_s", keys), "physics_step_s");
  EXPECT_EQ(closest_match("output", keys), "outputs");
  EXPECT_EQ(closest_match("seeds", keys), "seed");
}

TEST(ClosestMatch, StaysQuietWhenNothingIsClose) {
  const std::vector<std::string> keys = {"duration_s", "seed"};
  EXPECT_EQ(closest_match("colour", keys), std::nullopt);
  EXPECT_EQ(closest_match("sed", {}), std::nullopt);
  // Words under three letters get no guess, even at distance 1.
  EXPECT_EQ(closest_match("x", {"y"}), std::nullopt);
  EXPECT_EQ(closest_match("xm", {"x_m"}), std::nullopt);
  // The allowance is a third of the word: 6 letters allow 2 edits, not 3.
  EXPECT_EQ(closest_match("abcdef", {"abcxyz"}), std::nullopt);
  EXPECT_EQ(closest_match("abcdef", {"abcdyz"}), "abcdyz");
}

TEST(ClosestMatch, PrefersTheNearestAndTheFirstOnTies) {
  EXPECT_EQ(closest_match("materal", {"material", "materials"}), "material");
  EXPECT_EQ(closest_match("pointz", {"points", "pointy"}), "points");
}

}  // namespace
}  // namespace smartobj::core::common
