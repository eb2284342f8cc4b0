#include "seaforce/control/integral_sliding_mode_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control_test_support.hpp"
#include "seaforce/control/super_twisting_controller.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::input_with_spring_torque;
using testing::kDt;

ControllerInput hand_case() {
  return input_with_spring_torque(0.25, 3.0, 1.040, 0.3, 2.0, -50.0, 20.0);
}

IntegralSlidingModeController::Parameters hand_parameters(BoundaryKind boundary) {
  IntegralSlidingModeController::Parameters p;
  p.boundary = boundary;
  p.lambda1 = 100.0;
  p.lambda2 = 2000.0;  // k_p = Jm/k 2000 - 1 = -0.2115385, k_d = Jm/k 100 = 0.0394231
  p.reinitialize = false;
  return p;
}

// Eq. (19) by hand for e = -0.05, e' = 1:
//   -k_p e - k_d e' + Jm/k tau_d'' + tau_d + Jm theta_h''
//   = -0.0105769 - 0.0394231 - 0.0197115 + 0.3 + 0.0082 = 0.2384885 Nm.
constexpr double kHandTauEq = 0.2384884615;

TEST(IntegralSlidingModeController, EquivalentControlMatchesHandComputedEq19) {
  auto p = hand_parameters(BoundaryKind::kSign);
  p.switching_gain = 0.0;
  IntegralSlidingModeController ism(p, kDt);
  EXPECT_NEAR(ism.equivalent_control_gains().k_p, 0.00041 / 1.040 * 2000.0 - 1.0, 1e-12);
  const ControllerOutput out = ism.update(hand_case());
  EXPECT_NEAR(out.tau_m, kHandTauEq, 1e-9);
  EXPECT_NEAR(out.w, -4.0, 1e-12);  // integral still zero on the first sample
}

TEST(IntegralSlidingModeController, IsmAddsTheSignTermAndIntegratesTheError) {
  IntegralSlidingModeController ism(hand_parameters(BoundaryKind::kSign), kDt);
  EXPECT_NEAR(ism.update(hand_case()).tau_m, kHandTauEq + 0.5, 1e-9);
  const ControllerOutput second = ism.update(hand_case());
  EXPECT_NEAR(second.w, -4.0 + 2000.0 * (-0.05 * kDt), 1e-12);
  EXPECT_NEAR(ism.state().surface.integral, 2.0 * -0.05 * kDt, 1e-15);
}

TEST(IntegralSlidingModeController, IlaUsesTheLinearBoundaryOfEq7) {
  IntegralSlidingModeController ila(hand_parameters(BoundaryKind::kLinear), kDt);
  const ControllerOutput out = ila.update(hand_case());
  EXPECT_NEAR(out.tau_m, kHandTauEq - 0.5 * (-4.0 / 20.0), 1e-9);
  EXPECT_FALSE(out.status.has(kStatusOutsideBoundary));
  ControllerInput far = hand_case();
  far.omega_m += 30.0 / 1.040;  // w = 26 > Phi
  EXPECT_TRUE(ila.update(far).status.has(kStatusOutsideBoundary));
}

TEST(IntegralSlidingModeController, FirstUpdateIsOnTheSurfaceAndAppliesOnlyTauEq) {
  auto p = hand_parameters(BoundaryKind::kSign);
  p.reinitialize = true;
  IntegralSlidingModeController ism(p, kDt);
  const ControllerOutput out = ism.update(hand_case());
  EXPECT_TRUE(out.status.has(kStatusSurfaceReset));
  EXPECT_NEAR(out.w, 0.0, 1e-12);
  EXPECT_NEAR(out.tau_m, kHandTauEq - 0.5 * sign(out.w), 1e-9);
}

// Eq. (21) computed here from the inputs alone: the surface w = e' + lambda1 e + lambda2 I with
// I the forward-Euler integral of the previous samples' errors (Eq. 18), the resonator driven by
// that w, and tau = tau_eq - g (w / Phi + k_r r). The controller's own w is never used, so a
// wrong integrator step (a doubled dt) fails.
TEST(IntegralSlidingModeController, IlarInsideTheBoundaryIsEq21) {
  auto p = hand_parameters(BoundaryKind::kLinearResonator);
  p.resonator = {4.0, 0.9, 0.2};
  IntegralSlidingModeController ilar(p, kDt);
  Resonator reference;
  reference.configure(4.0, 0.9, kDt);
  Resonator::State rs;
  const double e = -0.05;  // tau_s - tau_d of hand_case() [Nm]
  const double e_dot = 1.0;
  double integral = 0.0;
  // Constant inputs: w grows by lambda2 e dt = -1/30 Nm/s each sample and stays inside Phi = 20.
  for (int i = 0; i < 50; ++i) {
    const double w = e_dot + 100.0 * e + 2000.0 * integral;
    const ControllerOutput out = ilar.update(hand_case());
    ASSERT_NEAR(out.w, w, 1e-9) << i;
    ASSERT_LT(std::abs(w), 20.0);
    const double r = reference.step(rs, w);
    ASSERT_NEAR(out.tau_m, kHandTauEq - 0.5 * (w / 20.0 + 0.2 * r), 1e-9) << i;
    ASSERT_NEAR(ilar.state().resonator_output, r, 1e-12);
    integral += e * kDt;
    ASSERT_NEAR(ilar.state().surface.integral, integral, 1e-15) << i;
  }
}

TEST(IntegralSlidingModeController, IlarResonatorSeesOnlyTheClippedSurface) {
  auto p = hand_parameters(BoundaryKind::kLinearResonator);
  p.resonator = {4.0, 0.9, 0.2};
  IntegralSlidingModeController ilar(p, kDt);
  ControllerInput far = hand_case();
  far.omega_m += 500.0 / 1.040;  // w ~ 500 >> Phi, for a whole second
  double peak = 0.0;
  double previous = 0.0;
  double largest_jump = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const ControllerOutput out = ilar.update(far);
    ASSERT_TRUE(out.status.has(kStatusOutsideBoundary));
    peak = std::max(peak, std::abs(ilar.state().resonator_output));
    largest_jump = std::max(largest_jump, std::abs(ilar.state().resonator_output - previous));
    previous = ilar.state().resonator_output;
  }
  // Input clipped at Phi = 20; psi = 0.9 overshoots a step by exp(-pi psi/sqrt(1-psi^2)) = 0.15%.
  EXPECT_LE(peak, 20.0 * 1.0016);
  EXPECT_NEAR(previous, 20.0, 1e-3);
  EXPECT_LT(largest_jump, 0.5);  // continuous: small steps at 3 kHz
}

TEST(IntegralSlidingModeController, ZeroProportionalGainBoundsTheEffortUnderAHugeError) {
  // Appendix A: with lambda2 = k/Jm the command is bounded by the tau_d terms, k_d |e'| and g,
  // however large e is. The torque limit is raised so that it cannot hide a violation.
  for (BoundaryKind boundary :
       {BoundaryKind::kSign, BoundaryKind::kLinear, BoundaryKind::kLinearResonator}) {
    IntegralSlidingModeController::Parameters p;
    p.boundary = boundary;
    p.torque_limit = 1000.0;
    IntegralSlidingModeController c(p, kDt);
    ASSERT_EQ(c.equivalent_control_gains().k_p, 0.0);
    const double k_d = c.equivalent_control_gains().k_d;
    const double resonator_bound = boundary == BoundaryKind::kLinearResonator
                                       ? p.resonator.gain * p.boundary_layer * 1.0031
                                       : 0.0;
    for (double e : {1e3, -1e5, 1e6, -1e6}) {
      for (int i = 0; i < 200; ++i) {
        const double e_dot = i % 2 == 0 ? 1.0 : -2.0;
        const ControllerInput in =
            input_with_spring_torque(0.3 + e, 2.0 + e_dot, 1.040, 0.3, 2.0, -50.0, 20.0);
        const ControllerOutput out = c.update(in);
        const double bound = 0.3 + 0.00041 / 1.040 * 50.0 + 0.00041 * 20.0 + k_d * std::abs(e_dot) +
                             p.switching_gain * (1.0 + resonator_bound);
        ASSERT_LE(std::abs(out.tau_m), bound + 1e-9) << "e = " << e << ", sample " << i;
        ASSERT_FALSE(out.status.has(kStatusSaturated));
      }
    }
  }
}

TEST(SuperTwistingController, ZeroProportionalGainBoundsTheEffortUnderAHugeError) {
  SuperTwistingController::Parameters p;
  p.torque_limit = 1000.0;
  SuperTwistingController c(p, kDt);
  ASSERT_EQ(c.equivalent_control_gains().k_p, 0.0);
  const double k_d = c.equivalent_control_gains().k_d;
  for (double e : {1e3, -1e6, 1e6}) {
    for (int i = 0; i < 200; ++i) {
      const double e_dot = i % 2 == 0 ? 1.0 : -2.0;
      const ControllerOutput out =
          c.update(input_with_spring_torque(0.3 + e, 2.0 + e_dot, 1.040, 0.3, 2.0, -50.0, 20.0));
      const double bound = 0.3 + 0.00041 / 1.040 * 50.0 + 0.00041 * 20.0 + k_d * std::abs(e_dot) +
                           p.proportional_gain * std::sqrt(p.reset_threshold) + p.integral_limit;
      ASSERT_LE(std::abs(out.tau_m), bound + 1e-9) << "e = " << e << ", sample " << i;
    }
  }
}

TEST(SuperTwistingController, IntegralTermMovesAgainstTheSurfaceAndIsClipped) {
  SuperTwistingController::Parameters p;
  p.lambda1 = 100.0;
  p.lambda2 = 2000.0;
  p.reinitialize = false;
  p.proportional_gain = 0.02;
  p.integral_gain = 20.0;
  p.integral_limit = 0.2;
  SuperTwistingController c(p, kDt);
  // w = -4 < 0: u = tau_eq + alpha sqrt(4) + z, and z grows by beta dt each sample.
  const ControllerOutput first = c.update(hand_case());
  EXPECT_NEAR(first.tau_m, kHandTauEq + 0.02 * 2.0, 1e-9);
  EXPECT_NEAR(c.state().z, 20.0 * kDt, 1e-15);
  for (int i = 0; i < 3000; ++i) (void)c.update(hand_case());
  EXPECT_DOUBLE_EQ(c.state().z, 0.2);
}

TEST(IntegralSlidingModeController, ReinitialisationKeepsWWithinThresholdForRandomInputs) {
  for (BoundaryKind boundary :
       {BoundaryKind::kSign, BoundaryKind::kLinear, BoundaryKind::kLinearResonator}) {
    IntegralSlidingModeController::Parameters p;
    p.boundary = boundary;
    IntegralSlidingModeController c(p, kDt);
    testing::PlausibleInputs inputs(31);
    int resets = 0;
    for (int i = 0; i < 20000; ++i) {
      const ControllerOutput out = c.update(inputs.next());
      ASSERT_LE(std::abs(out.w), p.reset_threshold) << "sample " << i;
      resets += out.status.has(kStatusSurfaceReset) ? 1 : 0;
    }
    EXPECT_GT(resets, 100);  // the random inputs do push w beyond w_th
  }
  SuperTwistingController stw;
  testing::PlausibleInputs inputs(32);
  for (int i = 0; i < 20000; ++i) {
    ASSERT_LE(std::abs(stw.update(inputs.next()).w), stw.parameters().reset_threshold);
  }
}

TEST(IntegralSlidingModeController, ConfigureRejectsAResonatorAboveNyquistNamingIt) {
  IntegralSlidingModeController c;
  IntegralSlidingModeController::Parameters p;
  p.boundary = BoundaryKind::kLinearResonator;
  p.resonator.frequency = 1400.0;
  try {
    c.configure(p, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.resonator.frequency = 1400"),
              std::string::npos)
        << e.what();
  }
  // Unchanged after the failed configure.
  EXPECT_EQ(c.parameters().resonator.frequency, 4.0);
  p = {};
  p.boundary = BoundaryKind::kLinear;
  p.boundary_layer = 0.0;
  EXPECT_THROW(c.configure(p, kDt), ConfigError);
  p.boundary = BoundaryKind::kSign;  // sign(w) has no boundary layer: nothing to refuse
  EXPECT_NO_THROW(c.configure(p, kDt));
}

}  // namespace
}  // namespace seaforce
