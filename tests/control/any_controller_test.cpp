#include "seaforce/control/any_controller.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

using testing::config_of;
using testing::kDt;

template <class... Laws>
constexpr bool all_are_controllers(LawList<Laws...>) {
  return (Controller<Laws> && ...);
}
static_assert(Controller<AnyController>);
static_assert(all_are_controllers(ControllerLaws{}));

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
  EXPECT_EQ(descriptions.size(), kControllerRegistry.size());
  EXPECT_EQ(to_string(ControllerKind::kIlar), "ilar");
  EXPECT_EQ(parse_controller_kind("adaptive"), ControllerKind::kAdaptive);
  EXPECT_FALSE(parse_controller_kind("ILA").has_value());
  EXPECT_FALSE(parse_controller_kind("").has_value());
}

TEST(ControllerConfig, DefaultsAreValidAndLambdasMayBeAuto) {
  ControllerConfig c;
  EXPECT_EQ(c.validate(), std::nullopt);
  testing::ism(c).lambda1 = 80.0;
  testing::ism(c).lambda2 = kNaN;
  EXPECT_EQ(c.validate(), std::nullopt);
}

TEST(ControllerConfig, ValidateNamesEveryBadField) {
  struct Case {
    ControllerKind kind;
    const char* field;
    double value;
    std::string expected;
  };
  const Case cases[] = {
      {ControllerKind::kIlar, "lambda1", -3.0, "controller.lambda1 = -3"},
      {ControllerKind::kIlar, "lambda2", kInf, "controller.lambda2 = inf"},
      {ControllerKind::kSm, "lambda1", 0.0, "controller.lambda1 = 0"},
      {ControllerKind::kIlar, "switching_gain", -0.5, "controller.switching_gain = -0.5"},
      {ControllerKind::kIla, "boundary_layer", 0.0, "controller.boundary_layer = 0"},
      {ControllerKind::kIsm, "reset_threshold", kNaN, "controller.reset_threshold = nan"},
      {ControllerKind::kPid, "torque_limit", 0.0, "controller.torque_limit = 0"},
      {ControllerKind::kIlar, "resonator.frequency", -4.0, "controller.resonator.frequency = -4"},
      {ControllerKind::kIlar, "resonator.damping", 0.0, "controller.resonator.damping = 0"},
      {ControllerKind::kIlar, "resonator.gain", -1.0, "controller.resonator.gain = -1"},
      {ControllerKind::kStw, "proportional_gain", -1.0, "controller.proportional_gain = -1"},
      {ControllerKind::kStw, "integral_gain", -1.0, "controller.integral_gain = -1"},
      {ControllerKind::kStw, "integral_limit", -0.2, "controller.integral_limit = -0.2"},
      {ControllerKind::kPid, "p_gain", -10.0, "controller.p_gain = -10"},
      {ControllerKind::kPid, "i_gain", -4.0, "controller.i_gain = -4"},
      {ControllerKind::kPd, "d_gain", -0.078, "controller.d_gain = -0.078"},
      {ControllerKind::kPd, "integral_rolloff", -1.0, "controller.integral_rolloff = -1"},
      {ControllerKind::kPid, "derivative_cutoff", -1.0, "controller.derivative_cutoff = -1"},
      {ControllerKind::kPd, "feedforward_gain", kNaN, "controller.feedforward_gain = nan"},
      {ControllerKind::kAdaptive, "reference_bandwidth", 0.0, "controller.reference_bandwidth = 0"},
      {ControllerKind::kAdaptive, "tracking_bandwidth", -8.0, "controller.tracking_bandwidth = -8"},
      {ControllerKind::kAdaptive, "adaptation_rate_b", -0.5, "controller.adaptation_rate_b = -0.5"},
      {ControllerKind::kAdaptive, "adaptation_rate_c", -50.0, "controller.adaptation_rate_c = -50"},
      {ControllerKind::kAdaptive, "forgetting", -0.01, "controller.forgetting = -0.01"},
      {ControllerKind::kAdaptive, "robust_gain", 2.0, "controller.robust_gain = 2"},
      {ControllerKind::kAdaptive, "estimate_limit", 0.0, "controller.estimate_limit = 0"},
      {ControllerKind::kAdaptive, "initial_b", 100.0, "controller.initial_b = 100"},
      {ControllerKind::kSm, "nominal.spring_stiffness", -1.0,
       "controller.nominal.spring_stiffness"},
  };
  for (const Case& test : cases) {
    ControllerConfig c(test.kind);
    double* field = find_number(c, test.field);
    ASSERT_NE(field, nullptr) << to_string(test.kind) << " " << test.field;
    *field = test.value;
    const std::string error = error_of(c);
    EXPECT_EQ(error.rfind(test.expected, 0), 0u)
        << "expected '" << test.expected << "', got '" << error << "'";
  }
}

TEST(ControllerConfig, ValidateRefusesParametersThatAreNotTheKinds) {
  // ILA's boundary changed by hand would make the kind say one law and the parameters another.
  ControllerConfig c(ControllerKind::kIla);
  testing::ism(c).boundary = BoundaryKind::kSign;
  EXPECT_NE(error_of(c).find("controller.kind = ila: the parameters held are not"),
            std::string::npos)
      << error_of(c);
}

TEST(ControllerConfig, ValidateUsesThePrefix) {
  ControllerConfig c;
  testing::ism(c).switching_gain = -1.0;
  EXPECT_EQ(c.validate("scenario.controller").value(),
            "scenario.controller.switching_gain = -1 is out of range: allowed [0, 100] Nm");
}

TEST(ControllerConfig, ChangingTheKindKeepsTheValuesSetAndTakesTheNewPresetForTheRest) {
  ControllerConfig c(ControllerKind::kIla);
  testing::ism(c).switching_gain = 0.7;
  c.nominal().spring_stiffness = 1.2;
  c.set_kind(ControllerKind::kSm);
  EXPECT_EQ(testing::sm(c).switching_gain, 0.7);  // shared and set: kept
  EXPECT_EQ(c.nominal().spring_stiffness, 1.2);
  c.set_kind(ControllerKind::kIlar);
  EXPECT_EQ(testing::ism(c).switching_gain, 0.7);
  EXPECT_EQ(testing::ism(c).boundary_layer, 20.0);  // SM has none: ILAR's preset
  EXPECT_EQ(testing::ism(c).resonator.gain, 0.2);
  EXPECT_EQ(testing::ism(c).boundary, BoundaryKind::kLinearResonator);
  c.set_kind(ControllerKind::kIlar);  // the same kind: nothing changes
  EXPECT_EQ(testing::ism(c).switching_gain, 0.7);

  // PID and PD share every field; only the values set on purpose carry over.
  ControllerConfig pid(ControllerKind::kPid);
  pid.set_kind(ControllerKind::kPd);
  EXPECT_EQ(testing::pid(pid).p_gain, 1.3);
  EXPECT_EQ(testing::pid(pid).feedforward_gain, 2.64);
  ControllerConfig tuned(ControllerKind::kPid);
  testing::pid(tuned).p_gain = 5.0;
  tuned.set_kind(ControllerKind::kPd);
  EXPECT_EQ(testing::pid(tuned).p_gain, 5.0);
  EXPECT_EQ(testing::pid(tuned).d_gain, 0.078);
  EXPECT_EQ(tuned.validate(), std::nullopt);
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

TEST(MakeController, RejectsABadConfigNamingTheYamlFieldAndKeepsTheOldController) {
  ControllerConfig bad = config_of(ControllerKind::kPd);
  testing::pid(bad).d_gain = -1.0;
  try {
    (void)make_controller(bad, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.d_gain = -1"), std::string::npos);
  }
  AnyController c = make_controller(config_of(ControllerKind::kStw), kDt);
  EXPECT_THROW(c.configure(bad, kDt), ConfigError);
  EXPECT_EQ(c.kind(), ControllerKind::kStw);
  ControllerConfig fast_resonator = config_of(ControllerKind::kIlar);
  testing::ism(fast_resonator).resonator.frequency = 900.0;  // valid alone, above 0.45/dt at 1 kHz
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
  IntegralSlidingModeController direct(testing::ism(config), kDt);
  testing::PlausibleInputs inputs(1);
  for (int i = 0; i < 1000; ++i) {
    const ControllerInput in = inputs.next();
    ASSERT_EQ(any.update(in).tau_m, direct.update(in).tau_m);
  }
  const auto state = any.state();
  ASSERT_TRUE(std::holds_alternative<IntegralSlidingModeController::State>(state));
  EXPECT_EQ(std::get<IntegralSlidingModeController::State>(state).w, direct.state().w);
}

TEST(AnyController, ImageIsTheActiveLawsAndRestoresItForEveryKind) {
  for (const ControllerRow& row : kControllerRegistry) {
    SCOPED_TRACE(std::string(row.name));
    AnyController any = make_controller(config_of(row.kind), 1.0 / 4000.0);
    const LawImage image = any.image();
    visit_law(any.law(), [&](const auto& law) {
      using C = std::decay_t<decltype(law)>;
      const LawImage direct = save_image(law);
      EXPECT_EQ(image.layout, direct.layout);
      EXPECT_EQ(image.checksum, direct.checksum);
      EXPECT_EQ(image.count, direct.count);
      C restored{kUnconfigured};
      ASSERT_EQ(restore_image(restored, image), ImageStatus::kOk);
      EXPECT_EQ(restored.dt(), 1.0 / 4000.0);
      testing::PlausibleInputs inputs(2);
      for (int i = 0; i < 300; ++i) {
        const ControllerInput in = inputs.next();
        ASSERT_EQ(any.update(in).tau_m, restored.update(in).tau_m) << i;
      }
    });
  }
}

}  // namespace
}  // namespace seaforce
