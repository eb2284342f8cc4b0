#include "seaforce/core/assert.hpp"

#include <gtest/gtest.h>

#include <string>

namespace seaforce {
namespace {

int demand_positive(int value) {
  SEAFORCE_DEMAND(value > 0, "value = " + std::to_string(value) + " must be positive");
  return value;
}

TEST(Demand, PassesAHoldingConditionThrough) { EXPECT_EQ(demand_positive(3), 3); }

TEST(Demand, ThrowsNamingTheConditionTheMessageAndThePlace) {
  try {
    (void)demand_positive(-2);
    FAIL() << "no InvariantError";
  } catch (const InvariantError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("value > 0 failed: value = -2 must be positive"), std::string::npos)
        << what;
    EXPECT_NE(what.find("assert_test.cpp:"), std::string::npos) << what;
  }
}

TEST(Demand, EvaluatesItsConditionOnceInEveryBuild) {
  int evaluations = 0;
  SEAFORCE_DEMAND(++evaluations > 0, "");
  EXPECT_EQ(evaluations, 1);
}

TEST(Assert, IsCompiledAwayInReleaseBuildsAndArmedInDebugBuilds) {
  int evaluations = 0;
  SEAFORCE_ASSERT(++evaluations > 0);
#ifdef NDEBUG
  EXPECT_EQ(evaluations, 0) << "a release build does not evaluate the condition";
#else
  EXPECT_EQ(evaluations, 1);
  EXPECT_DEATH(SEAFORCE_ASSERT(evaluations < 0), "evaluations < 0 failed");
#endif
}

}  // namespace
}  // namespace seaforce
