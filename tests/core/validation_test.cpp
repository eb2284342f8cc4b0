#include "seaforce/core/validation.hpp"

#include <gtest/gtest.h>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

TEST(Validator, MessageNamesFieldValueAndRange) {
  Validator v("controller");
  v.in_range("switching_gain", -1.0, 0.0, 100.0, "Nm");
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(*v.error(), "controller.switching_gain = -1 is out of range: allowed [0, 100] Nm");
}

TEST(Validator, KeepsOnlyTheFirstError) {
  Validator v("plant");
  v.positive("spring_stiffness", 0.0, 1e6, "Nm/rad").positive("motor_inertia", -1.0, 1.0);
  EXPECT_NE(v.error()->find("plant.spring_stiffness = 0"), std::string::npos);
  EXPECT_THROW(v.throw_if_invalid(), ConfigError);
}

TEST(Validator, RejectsNonFiniteValuesEvenInAnInfiniteRange) {
  Validator v;
  v.in_range("x", kNaN, -kInf, kInf);
  EXPECT_FALSE(v.ok());
  EXPECT_NE(v.error()->find("x = nan"), std::string::npos);
}

TEST(Numeric, ClampMapsNaNToZeroAndBoundsInfinity) {
  EXPECT_EQ(clamp_symmetric(kNaN, 2.0), 0.0);
  EXPECT_EQ(clamp_symmetric(kInf, 2.0), 2.0);
  EXPECT_EQ(clamp_symmetric(-kInf, 2.0), -2.0);
  EXPECT_EQ(clamp_symmetric(1.5, 2.0), 1.5);
  EXPECT_FALSE(is_finite(kNaN));
  EXPECT_FALSE(is_finite(-kInf));
  EXPECT_TRUE(is_finite(1e308));
}

}  // namespace
}  // namespace seaforce
