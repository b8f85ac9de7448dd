#include <gtest/gtest.h>

#include "core/nearest_name.hpp"

using skillforge::kernel::nearestName;

TEST(NearestName, FindsTyposIgnoringCase) {
  const std::vector<std::string> keys{"popSize", "nElite", "pMutate", "pCrossover"};
  EXPECT_EQ(nearestName("popsize", keys), "popSize");
  EXPECT_EQ(nearestName("pMutat", keys), "pMutate");
  EXPECT_EQ(nearestName("nElites", keys), "nElite");
}

TEST(NearestName, FindsTheOneNameAWordAbbreviates) {
  const std::vector<std::string> keys{"x", "positionTolerance", "orientationTolerance", "popSize", "popMutation"};
  EXPECT_EQ(nearestName("positionTol", keys), "positionTolerance");
  EXPECT_EQ(nearestName("orient", keys), "orientationTolerance");
  EXPECT_EQ(nearestName("popS", keys), "popSize");
  EXPECT_EQ(nearestName("pop", keys), "");  // two names begin so: no guess
}

TEST(NearestName, SuggestsNothingForAnotherWord) {
  EXPECT_EQ(nearestName("temperature", {"popSize", "nElite"}), "");
  EXPECT_EQ(nearestName("x", {}), "");
}
