// The analytic checks a tuner runs before simulating: the shipped gains pass, a resonator gain
// beyond the Routh-Hurwitz bound of Eq. (25) and an equivalent control that Eq. (17) declares
// unstable (continuous or sampled) are rejected with the reason, controllers without an
// analysis pass.

#include "seaforce/sim/analytic_limits.hpp"

#include <gtest/gtest.h>

#include <string>

#include "seaforce/analysis/boundary_dynamics.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/control/controller_registry.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

// Fields through the table, not the struct layout (controller configuration may be reorganised).
Scenario with_controller(const std::string& kind) {
  Scenario s;
  set_field(s, "controller.kind", kind);
  return s;
}
void set(Scenario& s, const std::string& path, double value) {
  set_field(s, path, format_number(value));
}
double number(const Scenario& s, const std::string& path) { return std::stod(get_field(s, path)); }

TEST(AnalyticLimits, ShippedGainsOfEverySlidingModeLawPass) {
  for (const ControllerRow& row : kControllerRegistry) {
    if (!outputs_sliding_variable(row.kind)) continue;
    const Scenario s = with_controller(std::string(row.name));
    ASSERT_FALSE(s.validate().has_value());
    EXPECT_FALSE(analytic_rejection(s).has_value()) << *analytic_rejection(s);
  }
}

TEST(AnalyticLimits, ResonatorGainAboveTheRouthBoundIsRejected) {
  Scenario s = with_controller("ilar");
  set(s, "controller.resonator.damping", 0.3);  // bound 0.1056 s/Nm (docs/tuning.md, section 5)
  const double bound = resonator_gain_bound(boundary_dynamics_from(s.controller)).upper;
  set(s, "controller.resonator.gain", 0.95 * bound);
  EXPECT_FALSE(analytic_rejection(s).has_value());
  set(s, "controller.resonator.gain", 1.05 * bound);
  const auto why = analytic_rejection(s);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("k_r bound"), std::string::npos) << *why;
  // ILA ignores the resonator: the same gains pass.
  set_field(s, "controller.kind", "ila");
  EXPECT_FALSE(analytic_rejection(s).has_value());
}

TEST(AnalyticLimits, SmWithALoopGainAboveC0IsContinuouslyUnstable) {
  // SM's k_p = -1 scaled by kt/kt_nom: unstable once the factor exceeds c0 = 1 + Jm/(Jl + J_h),
  // 1.234 with the held hand of the defaults.
  Scenario s = with_controller("sm");
  const double nominal = number(s, "controller.nominal.torque_constant");
  set(s, "plant.torque_constant", 1.2 * nominal);
  EXPECT_FALSE(analytic_rejection(s).has_value());
  set(s, "plant.torque_constant", 1.3 * nominal);
  const auto why = analytic_rejection(s);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("continuous loop is unstable with the held human"), std::string::npos)
      << *why;
}

TEST(AnalyticLimits, DerivativeGainTooHighForTheSampledLoopIsRejected) {
  // k_d = Jm/k lambda1 of 40 s at 3 kHz with one sample of delay: stable in continuous time,
  // not once sampled.
  Scenario s = with_controller("ism");
  set(s, "controller.lambda1", 1.0e5);
  const auto why = analytic_rejection(s);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("sampled loop is unstable"), std::string::npos) << *why;
}

TEST(AnalyticLimits, ControllersWithoutAnAnalysisPass) {
  for (const ControllerRow& row : kControllerRegistry) {
    if (outputs_sliding_variable(row.kind)) continue;
    EXPECT_FALSE(analytic_rejection(with_controller(std::string(row.name))).has_value())
        << row.name;
  }
}

}  // namespace
}  // namespace seaforce
