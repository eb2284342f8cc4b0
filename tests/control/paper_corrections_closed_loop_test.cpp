// Closed-loop checks of readings that docs/errata.md gives for what the paper leaves open or
// cannot explain with Eq. (8) alone: the passive PD's feed-forward (item 8), the adaptive
// controller's two adaptation rates (item 10) and the SM reaching time with friction (item 12).

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "closed_loop_support.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

using testing::ideal_scenario;
using testing::row_at;
using testing::with_step;

/// tau_s at the end of a 0.5 Nm step on the free wood frame with the passive PD.
double pd_free_load_final_torque(double feedforward_gain) {
  Scenario s = with_step(ideal_scenario(), 0.5, 0.05, 0.3);
  s.human.schedule = HumanSchedule::kFree;
  s.controller.set_kind(ControllerKind::kPd);
  seaforce::testing::pid(s.controller).feedforward_gain = feedforward_gain;
  return simulate(s).trace.column("tau_s").back();
}

TEST(PassivePd, StaticInverseFeedForwardMakesTheFreeLoadAccurate) {
  // With tau_m = f tau_d + P e_p + D e_p' on the wood frame, Eq. (17) gives the DC gain
  // (f + P) / (P + 1 + Jm/J_W): exactly 1 for f = 1 + Jm/J_W (the default, 2.64), 0.58 for f = 1.
  const ControllerConfig defaults(ControllerKind::kPd);
  const double p = seaforce::testing::pid(defaults).p_gain;
  const double c0 = 1.0 + 0.00041 / kWoodLoadInertia;
  EXPECT_NEAR(pd_free_load_final_torque(seaforce::testing::pid(defaults).feedforward_gain), 0.5,
              0.005);
  const double plain = pd_free_load_final_torque(1.0);
  EXPECT_NEAR(plain, 0.5 * (1.0 + p) / (p + c0), 0.005);
  EXPECT_LT(plain, 0.35);  // 42 % short of the step: not "accurate in the low impedance case"
}

struct AdaptiveRun {
  double rms_error;           ///< of tau_s - tau_r over [0.5, 3.0) s [Nm]
  double saturated_fraction;  ///< of those samples with |tau_m| at the torque limit [-]
};

/// The adaptive controller on the hold-release scenario with the given adaptation rates.
AdaptiveRun adaptive_run(double rate_b, double rate_c) {
  Scenario s;
  s.controller.set_kind(ControllerKind::kAdaptive);
  seaforce::testing::adaptive(s.controller).adaptation_rate_b = rate_b;
  seaforce::testing::adaptive(s.controller).adaptation_rate_c = rate_c;
  const SimulationResult r = simulate(s);
  const std::span<const double> tau_s = r.trace.column("tau_s");
  const std::span<const double> tau_r = r.trace.column("tau_r");
  const std::span<const double> tau_m = r.trace.column("tau_m");
  double sum = 0.0;
  std::size_t saturated = 0;
  const std::size_t first = row_at(r.trace, 0.5), last = row_at(r.trace, 3.0);
  for (std::size_t i = first; i < last; ++i) {
    sum += std::pow(tau_s[i] - tau_r[i], 2);
    if (std::abs(tau_m[i]) >= 0.999 * s.controller.torque_limit()) ++saturated;
  }
  const auto n = static_cast<double>(last - first);
  return {std::sqrt(sum / n), static_cast<double>(saturated) / n};
}

TEST(AdaptiveController, OneRateForBothEstimatesIsUnstable) {
  // Eq. (28) writes one rho. The regressor tau_s' is 2 pi f times tau_s (25 times at 4 Hz), so
  // the rate that adapts c-hat makes b-hat unstable in the sampled loop: the command then sits at
  // the torque limit, which alone keeps the run bounded. Measured: 8.5 mNm and never saturated
  // with the separate defaults, 112 mNm and saturated in 94 % of the samples with one rate.
  const AdaptiveController::Parameters defaults;
  const AdaptiveRun separate = adaptive_run(defaults.adaptation_rate_b, defaults.adaptation_rate_c);
  const AdaptiveRun common = adaptive_run(defaults.adaptation_rate_c, defaults.adaptation_rate_c);
  EXPECT_LT(separate.rms_error, 0.010);
  EXPECT_EQ(separate.saturated_fraction, 0.0);
  EXPECT_GT(common.rms_error, 5.0 * separate.rms_error);
  EXPECT_GT(common.saturated_fraction, 0.5);
}

/// Time from a step of `amplitude` to the first sample with w >= 0, SM with the frame held.
double sm_reaching_time(double amplitude, double motor_friction) {
  Scenario s = with_step(ideal_scenario(), amplitude, 0.05, 0.4);
  s.controller.set_kind(ControllerKind::kSm);
  s.plant.motor_friction = motor_friction;
  const SimulationResult r = simulate(s);
  const std::span<const double> t = r.trace.column("t");
  const std::span<const double> w = r.trace.column("w");
  const std::size_t start = testing::step_row(r.trace, amplitude);
  for (std::size_t i = start; i < w.size(); ++i) {
    if (w[i] >= 0.0) return t[i] - t[start];
  }
  return kInf;
}

TEST(SlidingMode, ReachingTimeIsLambdaAJmOverGkAndFrictionLengthensIt) {
  // w starts at -lambda A and is driven at (k/Jm) g, or (k/Jm)(g - f) against a Coulomb
  // friction f: t_reach = lambda A Jm / ((g - f) k). 0.3 Nm makes it 2.5 times the ideal, the
  // ratio between the prototype's reaching times (Fig. 10) and the ideal ones.
  const ControllerConfig c(ControllerKind::kSm);
  const double lambda = resolve_surface_gains(c).lambda1;
  const double jm_over_k = c.nominal().motor_inertia / c.nominal().spring_stiffness;
  const double g = seaforce::testing::sm(c).switching_gain;
  for (double amplitude : {0.5, 1.0}) {
    for (double friction : {0.0, 0.3}) {
      const double predicted = lambda * amplitude * jm_over_k / (g - friction);
      EXPECT_NEAR(sm_reaching_time(amplitude, friction), predicted, 0.03 * predicted)
          << "A = " << amplitude << " Nm, f = " << friction << " Nm";
    }
  }
}

}  // namespace
}  // namespace seaforce
