// Edit distance and "did you mean" suggestions.
#include <gtest/gtest.h>

#include "core/suggest.hpp"

namespace frazil {
namespace {

TEST(Suggest, EditDistanceCountsEditsAndTranspositions) {
  EXPECT_EQ(edit_distance("density", "density"), 0u);
  EXPECT_EQ(edit_distance("densty", "density"), 1u);   // deletion
  EXPECT_EQ(edit_distance("desnity", "density"), 1u);  // transposition
  EXPECT_EQ(edit_distance("dens1ty", "density"), 1u);  // substitution
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(Suggest, ClosestMatchOnlyForPlausibleTypos) {
  const std::vector<std::string> keys{"dt", "end_time", "steps"};
  EXPECT_EQ(closest_match("stpes", keys), "steps");
  EXPECT_EQ(closest_match("endtime", keys), "end_time");
  EXPECT_EQ(closest_match("DT", keys), "dt");  // case is ignored
  EXPECT_EQ(closest_match("viscosity", keys), std::nullopt);
  EXPECT_EQ(closest_match("x", std::vector<std::string>{}), std::nullopt);
}

}  // namespace
}  // namespace frazil
