#include "seaforce/control/sliding_mode_controller.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::input_with_spring_torque;
using testing::kDt;

// tau_d = 0.3 Nm, tau_d' = 2 Nm/s, tau_d'' = -50 Nm/s^2, tau_s = 0.25 Nm, tau_s' = 3 Nm/s,
// theta_h'' = 20 rad/s^2: e = -0.05 Nm, e' = 1 Nm/s.
ControllerInput hand_case() {
  return input_with_spring_torque(0.25, 3.0, 1.040, 0.3, 2.0, -50.0, 20.0);
}

TEST(SlidingModeController, EquivalentControlMatchesHandComputedEq14) {
  SlidingModeController::Parameters p;
  p.lambda1 = 100.0;
  p.switching_gain = 0.0;
  SlidingModeController sm(p, kDt);
  const ControllerOutput out = sm.update(hand_case());
  // w = e' + lambda e = 1 - 5 = -4.
  EXPECT_NEAR(out.w, -4.0, 1e-12);
  // Eq. (14): e - Jm lambda/k e' + Jm/k tau_d'' + tau_d + Jm theta_h''
  //   = -0.05 - 0.0394231 - 0.0197115 + 0.3 + 0.0082 = 0.1990654 Nm.
  EXPECT_NEAR(out.tau_m, 0.1990653846, 1e-9);
  EXPECT_NEAR(sm.state().tau_eq, 0.1990653846, 1e-9);
  EXPECT_TRUE(out.status.ok());
}

TEST(SlidingModeController, SwitchingTermOpposesTheSurface) {
  SlidingModeController::Parameters p;
  p.lambda1 = 100.0;
  p.switching_gain = 0.5;
  SlidingModeController sm(p, kDt);
  EXPECT_NEAR(sm.update(hand_case()).tau_m, 0.1990653846 + 0.5, 1e-9);  // w < 0
  ControllerInput above = hand_case();
  above.omega_m += 20.0 / 1.040;  // e' = 21: w = +16
  EXPECT_NEAR(sm.update(above).w, 16.0, 1e-9);
  EXPECT_NEAR(sm.update(above).tau_m,
              0.25 + 0.00041 / 1.040 * (-50.0 - 100.0 * 21.0) + 0.0082 - 0.5, 1e-9);
}

TEST(SlidingModeController, WithoutFeedForwardTheAccelerationIsIgnored) {
  SlidingModeController::Parameters p;
  p.lambda1 = 100.0;
  p.switching_gain = 0.0;
  p.acceleration_feedforward = false;
  SlidingModeController sm(p, kDt);
  EXPECT_NEAR(sm.update(hand_case()).tau_m, 0.1990653846 - 0.0082, 1e-9);
}

TEST(SlidingModeController, DefaultLambdaIsTheAppendixALambda1) {
  const SlidingModeController sm;
  EXPECT_NEAR(sm.parameters().lambda1, 2.0 * std::sqrt(1.040 / 0.00041), 1e-9);
}

TEST(SlidingModeController, ConfigureRejectsANegativeSwitchingGainNamingIt) {
  SlidingModeController sm;
  SlidingModeController::Parameters p;
  p.switching_gain = -1.0;
  try {
    sm.configure(p, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller.switching_gain = -1 is out of range: allowed [0, 100] Nm");
  }
  p = {};
  try {
    sm.configure(p, 0.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.dt = 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
