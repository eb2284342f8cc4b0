// The passive PD on a pure inertia load against the closed-loop transfer function of Eq. (17).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "closed_loop_support.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

using testing::ideal_scenario;
using testing::with_step;

TEST(PassivePd, StepOnAPureInertiaMatchesEq17) {
  // PD(s) = P + D s on e_p = tau_d - tau_s, no feed-forward, no derivative roll-off; the load is
  // the wood frame alone (J_l = J_W, J_h = 0). Eq. (17) with the plant of Eq. (16):
  //   tau_s = (P + D s) / (Jm/k s^2 + D s + P + 1 + Jm/J_W) tau_d.
  // The step's tau_d' is zero away from the jump (its impulse is not representable), so the
  // D s part of the numerator is not excited: the response is P / den to a step.
  // Tolerance 0.5% of the step (sampling and zero-order hold at 3 kHz, poles near 100 rad/s).
  const double amplitude = 0.5;
  Scenario s = with_step(ideal_scenario(), amplitude, 0.05, 0.2);
  s.human.schedule = HumanSchedule::kFree;
  s.controller.set_kind(ControllerKind::kPd);
  seaforce::testing::pid(s.controller).feedforward_gain = 0.0;
  seaforce::testing::pid(s.controller).derivative_cutoff = 0.0;
  const double p = seaforce::testing::pid(s.controller).p_gain;  // 1.3
  const double d = seaforce::testing::pid(s.controller).d_gain;  // 0.078 s
  const double a = 0.00041 / 1.040;
  const double c = p + 1.0 + 0.00041 / kWoodLoadInertia;
  // Roots of a s^2 + d s + c: a double pole near 100 rad/s (ERRATA 8).
  const std::complex<double> root = std::sqrt(std::complex<double>(d * d - 4.0 * a * c));
  const std::complex<double> p1 = (-d + root) / (2.0 * a);
  const std::complex<double> p2 = (-d - root) / (2.0 * a);
  EXPECT_NEAR(std::abs(p1), 100.0, 1.0);

  const SimulationResult r = simulate(s);
  const std::span<const double> t = r.trace.column("t");
  const std::span<const double> tau_s = r.trace.column("tau_s");
  const std::size_t start = testing::step_row(r.trace, amplitude);
  ASSERT_LT(start, r.trace.size());
  double worst = 0.0;
  for (std::size_t i = start; i < tau_s.size(); ++i) {
    const double tau = t[i] - t[start];
    const std::complex<double> modes =
        (p2 * std::exp(p1 * tau) - p1 * std::exp(p2 * tau)) / (p1 - p2);
    const double analytic = amplitude * p / c * (1.0 + modes.real());
    worst = std::max(worst, std::abs(tau_s[i] - analytic));
  }
  EXPECT_LT(worst, 0.005 * amplitude);
  EXPECT_NEAR(tau_s.back(), amplitude * p / c, 1e-3);  // DC gain P / (P + 1 + Jm/J_W) = 0.33
}

}  // namespace
}  // namespace seaforce
