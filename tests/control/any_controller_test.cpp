#include "seaforce/control/any_controller.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::config_of;
using testing::kDt;

static_assert(Controller<AnyController>);
static_assert(Controller<SlidingModeController>);
static_assert(Controller<IntegralSlidingModeController>);
static_assert(Controller<SuperTwistingController>);
static_assert(Controller<PassivePidController>);
static_assert(Controller<AdaptiveController>);

std::string error_of(const ControllerConfig& c) {
  const auto e = c.validate();
  return e ? *e : std::string();
}

TEST(ControllerKind, NamesRoundTripAndDescriptionsAreDistinct) {
  std::set<std::string> descriptions;
  for (ControllerKind kind : testing::kAllKinds) {
    const std::string_view name = to_string(kind);
    ASSERT_EQ(parse_controller_kind(name), kind) << name;
    const std::string_view d = describe(kind);
    EXPECT_FALSE(d.empty());
    EXPECT_EQ(d.find('\n'), std::string_view::npos);
    descriptions.insert(std::string(d));
  }
  EXPECT_EQ(descriptions.size(), 8u);
  EXPECT_EQ(to_string(ControllerKind::kIlar), "ilar");
  EXPECT_EQ(parse_controller_kind("adaptive"), ControllerKind::kAdaptive);
  EXPECT_FALSE(parse_controller_kind("ILA").has_value());
  EXPECT_FALSE(parse_controller_kind("").has_value());
}

TEST(ControllerConfig, DefaultsAreValidAndLambdasMayBeAuto) {
  ControllerConfig c;
  EXPECT_EQ(c.validate(), std::nullopt);
  c.lambda1 = 80.0;
  c.lambda2 = kNaN;
  EXPECT_EQ(c.validate(), std::nullopt);
}

TEST(ControllerConfig, ValidateNamesEveryBadField) {
  struct Case {
    void (*mutate)(ControllerConfig&);
    std::string expected;
  };
  const Case cases[] = {
      {[](ControllerConfig& c) { c.lambda1 = -3.0; }, "controller.lambda1 = -3"},
      {[](ControllerConfig& c) { c.lambda2 = kInf; }, "controller.lambda2 = inf"},
      {[](ControllerConfig& c) { c.switching_gain = -0.5; }, "controller.switching_gain = -0.5"},
      {[](ControllerConfig& c) { c.boundary_layer = 0.0; }, "controller.boundary_layer = 0"},
      {[](ControllerConfig& c) { c.reset_threshold = kNaN; }, "controller.reset_threshold = nan"},
      {[](ControllerConfig& c) { c.torque_limit = 0.0; }, "controller.torque_limit = 0"},
      {[](ControllerConfig& c) { c.resonator.frequency = -4.0; },
       "controller.resonator.frequency = -4"},
      {[](ControllerConfig& c) { c.resonator.damping = 0.0; }, "controller.resonator.damping = 0"},
      {[](ControllerConfig& c) { c.resonator.gain = -1.0; }, "controller.resonator.gain = -1"},
      {[](ControllerConfig& c) { c.stw.proportional_gain = -1.0; },
       "controller.stw.proportional_gain = -1"},
      {[](ControllerConfig& c) { c.stw.integral_gain = -1.0; },
       "controller.stw.integral_gain = -1"},
      {[](ControllerConfig& c) { c.stw.integral_limit = -0.2; },
       "controller.stw.integral_limit = -0.2"},
      {[](ControllerConfig& c) { c.pid.p_gain = -10.0; }, "controller.pid.p_gain = -10"},
      {[](ControllerConfig& c) { c.pid.i_gain = -4.0; }, "controller.pid.i_gain = -4"},
      {[](ControllerConfig& c) { c.pd.d_gain = -0.078; }, "controller.pd.d_gain = -0.078"},
      {[](ControllerConfig& c) { c.pd.integral_rolloff = -1.0; },
       "controller.pd.integral_rolloff = -1"},
      {[](ControllerConfig& c) { c.pid.derivative_cutoff = -1.0; },
       "controller.pid.derivative_cutoff = -1"},
      {[](ControllerConfig& c) { c.pd.feedforward_gain = kNaN; },
       "controller.pd.feedforward_gain = nan"},
      {[](ControllerConfig& c) { c.adaptive.reference_bandwidth = 0.0; },
       "controller.adaptive.reference_bandwidth = 0"},
      {[](ControllerConfig& c) { c.adaptive.tracking_bandwidth = -8.0; },
       "controller.adaptive.tracking_bandwidth = -8"},
      {[](ControllerConfig& c) { c.adaptive.adaptation_rate_b = -0.5; },
       "controller.adaptive.adaptation_rate_b = -0.5"},
      {[](ControllerConfig& c) { c.adaptive.adaptation_rate_c = -50.0; },
       "controller.adaptive.adaptation_rate_c = -50"},
      {[](ControllerConfig& c) { c.adaptive.forgetting = -0.01; },
       "controller.adaptive.forgetting = -0.01"},
      {[](ControllerConfig& c) { c.adaptive.robust_gain = 2.0; },
       "controller.adaptive.robust_gain = 2"},
      {[](ControllerConfig& c) { c.adaptive.estimate_limit = 0.0; },
       "controller.adaptive.estimate_limit = 0"},
      {[](ControllerConfig& c) { c.adaptive.initial_b = 100.0; },
       "controller.adaptive.initial_b = 100"},
      {[](ControllerConfig& c) { c.nominal.spring_stiffness = -1.0; },
       "controller.nominal.spring_stiffness"},
      {[](ControllerConfig& c) { c.kind = static_cast<ControllerKind>(42); }, "controller.kind"},
  };
  for (const Case& test : cases) {
    ControllerConfig c;
    test.mutate(c);
    const std::string error = error_of(c);
    EXPECT_EQ(error.rfind(test.expected, 0), 0u)
        << "expected '" << test.expected << "', got '" << error << "'";
  }
}

TEST(ControllerConfig, ValidateUsesThePrefix) {
  ControllerConfig c;
  c.switching_gain = -1.0;
  EXPECT_EQ(c.validate("scenario.controller").value(),
            "scenario.controller.switching_gain = -1 is out of range: allowed [0, 100] Nm");
}

TEST(MakeController, MapsEachKindToItsLaw) {
  EXPECT_TRUE(std::holds_alternative<SlidingModeController>(
      make_controller(config_of(ControllerKind::kSm), kDt).law()));
  for (auto [kind, boundary] : {std::pair{ControllerKind::kIsm, BoundaryKind::kSign},
                                std::pair{ControllerKind::kIla, BoundaryKind::kLinear},
                                std::pair{ControllerKind::kIlar, BoundaryKind::kLinearResonator}}) {
    const AnyController c = make_controller(config_of(kind), kDt);
    const auto* law = std::get_if<IntegralSlidingModeController>(&c.law());
    ASSERT_NE(law, nullptr);
    EXPECT_EQ(law->parameters().boundary, boundary);
    EXPECT_EQ(c.kind(), kind);
    EXPECT_NEAR(law->parameters().lambda2, 1.040 / 0.00041, 1e-9);  // NaN resolved
  }
  EXPECT_TRUE(std::holds_alternative<SuperTwistingController>(
      make_controller(config_of(ControllerKind::kStw), kDt).law()));
  EXPECT_TRUE(std::holds_alternative<AdaptiveController>(
      make_controller(config_of(ControllerKind::kAdaptive), kDt).law()));

  const AnyController pd = make_controller(config_of(ControllerKind::kPd), kDt);
  const auto* pd_law = std::get_if<PassivePidController>(&pd.law());
  ASSERT_NE(pd_law, nullptr);
  EXPECT_EQ(pd_law->parameters().p_gain, 1.3);
  EXPECT_EQ(pd_law->parameters().i_gain, 0.0);
  EXPECT_EQ(pd_law->parameters().feedforward_gain, 2.64);
  const AnyController pid = make_controller(config_of(ControllerKind::kPid), kDt);
  EXPECT_EQ(std::get<PassivePidController>(pid.law()).parameters().p_gain, 10.0);
}

TEST(MakeController, MapsTheSharedFields) {
  ControllerConfig c = config_of(ControllerKind::kIlar);
  c.switching_gain = 0.7;
  c.boundary_layer = 15.0;
  c.reset_threshold = 25.0;
  c.reinitialize = false;
  c.acceleration_feedforward = false;
  c.torque_limit = 1.2;
  c.resonator = {3.0, 0.5, 0.1};
  const auto p = integral_sliding_mode_parameters(c);
  EXPECT_EQ(p.switching_gain, 0.7);
  EXPECT_EQ(p.boundary_layer, 15.0);
  EXPECT_EQ(p.reset_threshold, 25.0);
  EXPECT_FALSE(p.reinitialize);
  EXPECT_FALSE(p.acceleration_feedforward);
  EXPECT_EQ(p.torque_limit, 1.2);
  EXPECT_EQ(p.resonator.frequency, 3.0);
  EXPECT_EQ(p.resonator.gain, 0.1);
  c.lambda1 = 77.0;
  EXPECT_EQ(sliding_mode_parameters(c).lambda, 77.0);
  c.stw.integral_limit = 0.3;
  EXPECT_EQ(super_twisting_parameters(c).integral_limit, 0.3);
  c.adaptive.adaptation_rate_c = 12.0;
  EXPECT_EQ(adaptive_parameters(c).adaptation_rate_c, 12.0);
}

TEST(MakeController, RejectsABadConfigNamingTheYamlFieldAndKeepsTheOldController) {
  ControllerConfig bad = config_of(ControllerKind::kPd);
  bad.pd.d_gain = -1.0;
  try {
    (void)make_controller(bad, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.pd.d_gain = -1"), std::string::npos);
  }
  AnyController c = make_controller(config_of(ControllerKind::kStw), kDt);
  EXPECT_THROW(c.configure(bad, kDt), ConfigError);
  EXPECT_EQ(c.kind(), ControllerKind::kStw);
  ControllerConfig fast_resonator = config_of(ControllerKind::kIlar);
  fast_resonator.resonator.frequency = 900.0;  // valid alone, above 0.45/dt at 1 kHz
  try {
    c.configure(fast_resonator, 1.0 / 1000.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.resonator.frequency = 900"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(c.configure(config_of(ControllerKind::kSm), -1.0), ConfigError);
  EXPECT_EQ(c.kind(), ControllerKind::kStw);
}

TEST(AnyController, DispatchesToTheSameLawAsTheConcreteType) {
  const ControllerConfig config = config_of(ControllerKind::kIlar);
  AnyController any = make_controller(config, kDt);
  IntegralSlidingModeController direct(integral_sliding_mode_parameters(config), kDt);
  testing::PlausibleInputs inputs(1);
  for (int i = 0; i < 1000; ++i) {
    const ControllerInput in = inputs.next();
    ASSERT_EQ(any.update(in).tau_m, direct.update(in).tau_m);
  }
  const auto state = any.state();
  ASSERT_TRUE(std::holds_alternative<IntegralSlidingModeController::State>(state));
  EXPECT_EQ(std::get<IntegralSlidingModeController::State>(state).w, direct.state().w);
}

}  // namespace
}  // namespace seaforce
