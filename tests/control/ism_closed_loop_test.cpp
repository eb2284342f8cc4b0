// Closed-loop physics of the integral sliding-mode controllers on the simulated SEA: the
// sliding-regime dynamics of Eq. (18) and their independence from the human (Section 4.2).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "closed_loop_support.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

using testing::ideal_scenario;
using testing::peak;
using testing::tracking_error;
using testing::with_step;

class IntegralSlidingModeStep : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(IntegralSlidingModeStep, ErrorFollowsTheCriticallyDampedSurfaceDynamics) {
  // After the step the re-initialisation (20) puts the state on w = 0, so the error obeys
  // e'' + lambda1 e' + lambda2 e = 0 with e(t0) = -A, e'(t0) = 0: with the Appendix A gains
  // e(t) = -A (1 + wn t) exp(-wn t), wn = sqrt(k/Jm). Same shape for every amplitude (Fig. 10).
  // Tolerance: 1% of the step (sampling at 3 kHz and the sign switching of ISM).
  const double wn = std::sqrt(1.040 / 0.00041);
  for (double amplitude : {0.5, 1.0}) {
    Scenario s = with_step(ideal_scenario(), amplitude, 0.05, 0.4);
    s.controller.set_kind(GetParam());
    const SimulationResult r = simulate(s);
    const std::vector<double> e = tracking_error(r.trace);
    const std::span<const double> t = r.trace.column("t");
    const std::size_t start = testing::step_row(r.trace, amplitude);
    ASSERT_LT(start, r.trace.size());
    ASSERT_NEAR(e[start], -amplitude, 1e-6);
    double worst = 0.0;
    for (std::size_t i = start; i < e.size(); ++i) {
      const double tau = t[i] - t[start];
      const double analytic = -amplitude * (1.0 + wn * tau) * std::exp(-wn * tau);
      worst = std::max(worst, std::abs(e[i] - analytic));
    }
    EXPECT_LT(worst, 0.01 * amplitude) << to_string(GetParam()) << ", A = " << amplitude;
    // And the state really was put back on the surface at the step.
    EXPECT_TRUE((r.trace.status()[start] & kStatusSurfaceReset) != 0);
  }
}

INSTANTIATE_TEST_SUITE_P(IsmAndIla, IntegralSlidingModeStep,
                         ::testing::Values(ControllerKind::kIsm, ControllerKind::kIla),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

/// Pairwise per-sample error difference over three very different humans, 4 Hz 0.2 Nm sine.
double worst_difference_across_humans(ControllerKind kind) {
  std::array<std::vector<double>, 3> errors;
  for (int human = 0; human < 3; ++human) {
    Scenario s = ideal_scenario();
    s.controller.set_kind(kind);
    s.sim.duration = 1.0;
    switch (human) {
      case 0:  // a pure inertia: 40 times the wood frame
        s.human.stiffness = 0.0;
        s.human.damping = 0.0;
        s.human.inertia = 0.01;
        break;
      case 1:  // a stiff co-contracted hand
        s.human.stiffness = 10.0;
        s.human.damping = 0.15;
        s.human.inertia = 0.0015;
        break;
      default:  // free air: the wood frame alone
        s.human.schedule = HumanSchedule::kFree;
        break;
    }
    errors[static_cast<std::size_t>(human)] = tracking_error(simulate(s).trace);
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < errors[0].size(); ++i) {
    for (const auto& a : errors) {
      for (const auto& b : errors) worst = std::max(worst, std::abs(a[i] - b[i]));
    }
  }
  return worst;
}

TEST(IntegralSlidingMode, ResponseIsTheSameForVeryDifferentHumanImpedances) {
  // The human enters only through theta_h'', which the equivalent control (19) cancels and the
  // sliding term rejects: the error trajectory is the surface's, whoever holds the link.
  // Tolerance 4 mNm = 2% of the reference amplitude, per sample, including the start.
  EXPECT_LT(worst_difference_across_humans(ControllerKind::kIsm), 0.004);
  EXPECT_LT(worst_difference_across_humans(ControllerKind::kIla), 0.004);
  // The passive PD, for contrast, responds very differently (Figs. 11-12): the test can fail.
  EXPECT_GT(worst_difference_across_humans(ControllerKind::kPd), 0.05);
}

}  // namespace
}  // namespace seaforce
