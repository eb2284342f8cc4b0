#include "seaforce/control/passive_pid_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::input_with_spring_torque;
using testing::kDt;

// tau_d = 0.3, tau_d' = 2, tau_s = 0.25, tau_s' = 3: e_p = 0.05 Nm, e_p' = -1 Nm/s.
ControllerInput hand_case() { return input_with_spring_torque(0.25, 3.0, 1.040, 0.3, 2.0); }

TEST(PassivePidController, FirstSampleMatchesTheHandComputedLaw) {
  PassivePidController::Parameters p;  // P = 10, I = 4, D = 0.1, f_ro = 1 Hz, f = 1
  p.derivative_cutoff = 0.0;
  PassivePidController pid(p, kDt);
  const double omega_ro = 2.0 * kPi;
  const double x1 = (1.0 - std::exp(-omega_ro * kDt)) / omega_ro * 0.05;
  const ControllerOutput out = pid.update(hand_case());
  EXPECT_NEAR(out.tau_m, 0.3 + 10.0 * 0.05 + 0.1 * -1.0 + 4.0 * x1, 1e-12);
  EXPECT_TRUE(std::isnan(out.w));
  EXPECT_NEAR(pid.state().integral, x1, 1e-15);
}

TEST(PassivePidController, DerivativeRollOffIsAFirstOrderLowPass) {
  PassivePidController::Parameters p;
  p.p_gain = 0.0;
  p.i_gain = 0.0;
  p.feedforward_gain = 0.0;
  p.d_gain = 1.0;
  p.derivative_cutoff = 100.0;
  PassivePidController pd(p, kDt);
  // Settle on e_p' = 0, then step it to -1: the D action follows 1 - exp(-2 pi 100 t).
  ControllerInput rest = input_with_spring_torque(0.0, 0.0, 1.040);
  for (int i = 0; i < 10; ++i) (void)pd.update(rest);
  ControllerInput step = input_with_spring_torque(0.0, 1.0, 1.040);
  for (int n = 1; n <= 60; ++n) {
    const double expected = -(1.0 - std::exp(-2.0 * kPi * 100.0 * n * kDt));
    ASSERT_NEAR(pd.update(step).tau_m, expected, 1e-12) << n;
  }
}

TEST(PassivePidController, LeakyIntegralSettlesOnErrorOverRolloff) {
  PassivePidController::Parameters p;
  p.p_gain = 0.0;
  p.d_gain = 0.0;
  p.feedforward_gain = 0.0;
  PassivePidController pid(p, kDt);
  ControllerOutput out;
  for (int i = 0; i < 5 * 3000; ++i)
    out = pid.update(input_with_spring_torque(0.25, 0.0, 1.040, 0.3));
  // I / (s + 2 pi f_ro) at DC: 4 * 0.05 / (2 pi).
  EXPECT_NEAR(out.tau_m, 4.0 * 0.05 / (2.0 * kPi), 1e-6);
}

TEST(PassivePidController, AntiWindupBoundsAPureIntegrator) {
  PassivePidController::Parameters p;
  p.integral_rolloff = 0.0;  // pure integrator: would wind up without the clamp
  p.p_gain = 0.0;
  p.d_gain = 0.0;
  p.feedforward_gain = 0.0;
  PassivePidController pid(p, kDt);
  for (int i = 0; i < 30000; ++i) (void)pid.update(input_with_spring_torque(0.0, 0.0, 1.040, 1.0));
  EXPECT_NEAR(p.i_gain * pid.state().integral, p.torque_limit, 1e-12);
  // Unwinds at once when the error reverses: no stored excess.
  const ControllerOutput out = pid.update(input_with_spring_torque(2.0, 0.0, 1.040, 1.0));
  EXPECT_LT(out.tau_m, p.torque_limit);
}

TEST(PassivePidController, PdGainsHaveNoIntegralAction) {
  PassivePidController::Parameters p;
  p.p_gain = 1.3;
  p.i_gain = 0.0;
  p.d_gain = 0.078;
  p.feedforward_gain = 2.64;
  PassivePidController pd(p, kDt);
  ControllerOutput out;
  for (int i = 0; i < 3000; ++i) out = pd.update(input_with_spring_torque(0.25, 0.0, 1.040, 0.3));
  EXPECT_NEAR(out.tau_m, 2.64 * 0.3 + 1.3 * 0.05, 1e-12);
  EXPECT_EQ(pd.state().integral, 0.0);
}

TEST(PassivePidController, ConfigureRejectsNegativeGainsNamingThem) {
  PassivePidController pid;
  PassivePidController::Parameters p;
  p.d_gain = -0.1;
  try {
    pid.configure(p, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "controller.d_gain = -0.1 is out of range: allowed [0, 10] s");
  }
}

}  // namespace
}  // namespace seaforce
