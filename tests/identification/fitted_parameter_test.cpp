// The bounds of a fitted field are the user's or the field's own allowed range, and either way
// within what Scenario::validate() accepts.

#include "seaforce/identification/fitted_parameter.hpp"

#include <gtest/gtest.h>

#include <string>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

bool accepted(const std::string& path, double value) {
  Scenario s;
  set_field(s, path, format_number(value));
  return !s.validate_fields().has_value();
}

// For every numeric plant.* and human.* field the default range is one validate() agrees with:
// both ends accepted, and just beyond the upper end rejected.
TEST(FittedParameter, DefaultBoundsAreTheFieldsAllowedRange) {
  int checked = 0;
  for (const FieldInfo& f : scenario_fields()) {
    if (f.type != FieldType::kNumber) continue;
    if (f.path.rfind("plant.", 0) != 0 && f.path.rfind("human.", 0) != 0) continue;
    const Scenario s;
    if (f.path == "human.release_time") {
      // The run's duration bounds it, not its own range: the user must give LO:HI.
      EXPECT_THROW((void)fitted_parameter(s, f.path), ConfigError);
      continue;
    }
    const FittedParameter p = fitted_parameter(s, f.path);
    EXPECT_TRUE(accepted(f.path, p.lower)) << f.path << " lower " << p.lower;
    EXPECT_TRUE(accepted(f.path, p.upper)) << f.path << " upper " << p.upper;
    EXPECT_FALSE(accepted(f.path, p.upper * 1.001 + 1e-9)) << f.path;
    EXPECT_LE(p.lower, p.initial) << f.path;
    EXPECT_GE(p.upper, p.initial) << f.path;
    ++checked;
  }
  EXPECT_GT(checked, 15);
}

TEST(FittedParameter, UserBoundsAreCheckedAgainstTheField) {
  const Scenario s;
  const FittedParameter k = fitted_parameter(s, "plant.spring_stiffness=0.5:2");
  EXPECT_EQ(k.lower, 0.5);
  EXPECT_EQ(k.upper, 2.0);
  EXPECT_EQ(k.initial, s.plant.spring_stiffness);
  EXPECT_THROW((void)fitted_parameter(s, "plant.spring_stiffness=-1:2"), ConfigError);
  EXPECT_THROW((void)fitted_parameter(s, "plant.spring_stiffness=2:1"), ConfigError);
  EXPECT_THROW((void)fitted_parameter(s, "plant.spring_stiffness=2:3"), ConfigError);  // start
  EXPECT_THROW((void)fitted_parameter(s, "plant.spring_stifness"), ConfigError);
  EXPECT_THROW((void)fitted_parameter(s, "human.schedule"), ConfigError);
  EXPECT_THROW((void)fitted_parameter(s, "sim.control_rate"), ConfigError);
}

}  // namespace
}  // namespace seaforce
