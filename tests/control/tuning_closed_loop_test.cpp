// The defaults chosen where the paper is silent (docs/controllers.md), checked on the
// 4 Hz / 0.2 Nm hold-then-release scenario of Figs. 4-9 with the prototype's sensors and friction
// (the default Scenario: release at 1.4 s). Errors are RMS of tau_s - tau_d over the held window
// [0.5, 1.4) s and the released window [1.9, 3.0) s; for the adaptive controller against its
// reference model output tau_r, the error Appendix B defines.

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "closed_loop_support.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

using testing::row_at;

struct PhaseErrors {
  double held = 0.0;      ///< RMS over [0.5, 1.4) s [Nm]
  double released = 0.0;  ///< RMS over [1.9, 3.0) s [Nm]
};

double rms_between(const Trace& trace, std::span<const double> target, double begin, double end) {
  const std::span<const double> tau_s = trace.column("tau_s");
  double sum = 0.0;
  const std::size_t first = row_at(trace, begin);
  const std::size_t last = row_at(trace, end);
  for (std::size_t i = first; i < last; ++i) sum += std::pow(tau_s[i] - target[i], 2);
  return std::sqrt(sum / static_cast<double>(last - first));
}

PhaseErrors hold_release_errors(const ControllerConfig& controller) {
  Scenario s;
  s.controller = controller;
  const SimulationResult r = simulate(s);
  const std::span<const double> target = controller.kind() == ControllerKind::kAdaptive
                                             ? r.trace.column("tau_r")
                                             : r.trace.column("tau_d");
  return {rms_between(r.trace, target, 0.5, 1.4), rms_between(r.trace, target, 1.9, 3.0)};
}

ControllerConfig config_of(ControllerKind kind) {
  ControllerConfig c;
  c.set_kind(kind);
  return c;
}

TEST(DefaultGains, IlarResonatorImprovesOnIlaWhileHeldAndReleased) {
  // Measured: ILA 28.1 / 19.5 mNm, ILAR (psi 0.9, k_r 0.2 s/Nm) 16.7 / 13.9 mNm.
  const PhaseErrors ila = hold_release_errors(config_of(ControllerKind::kIla));
  const PhaseErrors ilar = hold_release_errors(config_of(ControllerKind::kIlar));
  EXPECT_LT(ilar.held, 0.8 * ila.held);
  EXPECT_LT(ilar.released, 0.85 * ila.released);
}

TEST(DefaultGains, ResonatorGainAboveTheRouthHurwitzBoundDestabilisesIlar) {
  // beta < 2 psi (alpha^2 / wr + wr + 2 psi alpha), alpha = g (k/Jm) / Phi, beta = g (k/Jm) k_r.
  ControllerConfig config = config_of(ControllerKind::kIlar);
  seaforce::testing::IsmParameters& c = seaforce::testing::ism(config);
  const double gk = c.switching_gain * c.nominal.spring_stiffness / c.nominal.motor_inertia;
  const double alpha = gk / c.boundary_layer;
  const double wr = hz_to_rad_per_s(c.resonator.frequency);
  const double psi = c.resonator.damping;
  const double bound = 2.0 * psi * (alpha * alpha / wr + wr + 2.0 * psi * alpha) / gk;
  EXPECT_NEAR(bound, 0.4247, 1e-3);  // [s/Nm] with Table 1, g = 0.5 Nm, Phi = 20 Nm/s
  EXPECT_LT(c.resonator.gain, 0.5 * bound);

  const PhaseErrors within = hold_release_errors(config);
  c.resonator.gain = 1.2 * bound;
  const PhaseErrors beyond = hold_release_errors(config);
  EXPECT_GT(beyond.held, 4.0 * within.held);
  EXPECT_GT(beyond.released, 4.0 * within.released);
}

TEST(DefaultGains, SuperTwistingTracksBetterThanIla) {
  // Measured: STW 0.56 / 1.08 mNm (alpha 0.13, beta 20 Nm/s, |z| <= 0.2 Nm).
  const PhaseErrors ila = hold_release_errors(config_of(ControllerKind::kIla));
  const PhaseErrors stw = hold_release_errors(config_of(ControllerKind::kStw));
  EXPECT_LT(stw.held, 0.2 * ila.held);
  EXPECT_LT(stw.released, 0.2 * ila.released);
}

TEST(DefaultGains, AdaptiveFollowsItsReferenceModelInBothPhases) {
  // Measured: 6.8 / 4.8 mNm against tau_r (Table 4 of the paper: 6.0 / 6.2 mNm).
  const PhaseErrors ad = hold_release_errors(config_of(ControllerKind::kAdaptive));
  EXPECT_LT(ad.held, 0.010);
  EXPECT_LT(ad.released, 0.010);
  // The paper's 8 Hz for lambda as well leaves the held phase badly tracked: the reason for the
  // 16 Hz default.
  ControllerConfig slow = config_of(ControllerKind::kAdaptive);
  seaforce::testing::adaptive(slow).tracking_bandwidth = 8.0;
  EXPECT_GT(hold_release_errors(slow).held, 3.0 * ad.held);
}

}  // namespace
}  // namespace seaforce
