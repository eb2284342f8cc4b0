#include "seaforce/analysis/pd_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "seaforce/analysis/routh_hurwitz.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using Complex = std::complex<double>;

const NominalModel kTable1{};  // k = 1.040 Nm/rad, Jm = 0.00041, Jl = 0.00025 kg m^2
const double kNatural = std::sqrt(kTable1.spring_stiffness / kTable1.motor_inertia);
const double kLambda1 = 2.0 * kNatural;       // 100.73 rad/s (ERRATA 2)
const double kLambda2 = kNatural * kNatural;  // k/Jm: k_p = 0

PdLoop ism(double human_inertia) {
  return ism_equivalent_loop(kTable1, human_inertia, kLambda1, kLambda2);
}
PdLoop sm(double human_inertia) { return sm_equivalent_loop(kTable1, human_inertia, kLambda1); }

double max_real(const std::vector<Complex>& roots) {
  double m = -kInf;
  for (const auto& r : roots) m = std::max(m, r.real());
  return m;
}

TEST(PdLoop, EquivalentControlsHaveThePapersGains) {
  EXPECT_EQ(ism(0.0).proportional_gain, 0.0);  // lambda2 = k/Jm gives k_p = 0 (Appendix A)
  EXPECT_NEAR(ism(0.0).derivative_gain, kTable1.motor_inertia * kLambda1 / 1.040, 1e-15);
  EXPECT_EQ(sm(0.0).proportional_gain, -1.0);  // Eq. (14)
  const PdLoop stiffer = ism_equivalent_loop(kTable1, 0.0, kLambda1, 2.0 * kLambda2);
  EXPECT_NEAR(stiffer.proportional_gain, 1.0, 1e-12);
}

TEST(PdLoop, ClosedLoopIsEq17AndTheUnityFeedbackOfTheLoopGain) {
  PdLoop loop = ism(0.003);
  loop.proportional_gain = 0.4;
  const TransferFunction f = closed_loop_transfer(loop);
  const double c0 = 1.0 + 0.00041 / (0.00025 + 0.003);
  EXPECT_NEAR(loop.load_coefficient(), c0, 1e-15);
  ASSERT_EQ(f.denominator.coefficients.size(), 3u);
  EXPECT_NEAR(f.denominator.coefficients[0], 0.00041 / 1.040, 1e-18);
  EXPECT_NEAR(f.denominator.coefficients[1], loop.derivative_gain, 1e-18);
  EXPECT_NEAR(f.denominator.coefficients[2], 0.4 + c0, 1e-15);
  const TransferFunction g = unity_feedback(loop_transfer(loop));
  for (double w : {0.5, 30.0, 300.0}) {
    EXPECT_NEAR(std::abs(evaluate(f, {0.0, w}) - evaluate(g, {0.0, w})), 0.0, 1e-12) << w;
  }
  EXPECT_NEAR(dc_gain(f), 0.4 / (0.4 + c0), 1e-15);
}

TEST(PdLoop, PolesMatchTheQuadraticFormula) {
  // ISM, wood load, no human: s^2 + lambda1 s + c0 k/Jm with c0 = 1 + 0.00041/0.00025 = 2.64.
  const auto p = closed_loop_poles(ism(0.0));
  ASSERT_EQ(p.size(), 2u);
  const double c0k = 2.64 * kLambda2;
  const double imag = std::sqrt(c0k - kLambda1 * kLambda1 / 4.0);
  EXPECT_NEAR(p[0].real(), -kLambda1 / 2.0, 1e-10);
  EXPECT_NEAR(p[0].imag(), -imag, 1e-10);
  EXPECT_NEAR(p[1].imag(), imag, 1e-10);
  EXPECT_NEAR(p[1].real(), -50.3645, 1e-4);  // by hand: lambda1 / 2
  EXPECT_NEAR(p[1].imag(), 64.4981, 1e-4);   // by hand: sqrt(6696.6 - 2536.6)

  // SM with J_h = 0.01: s^2 + lambda s + k/(Jl + J_h), two real poles, one slow.
  const auto q = closed_loop_poles(sm(0.01));
  const double c = 1.040 / (0.00025 + 0.01);
  const double root = std::sqrt(kLambda1 * kLambda1 - 4.0 * c);
  EXPECT_NEAR(q[0].real(), (-kLambda1 - root) / 2.0, 1e-9);
  EXPECT_NEAR(q[1].real(), (-kLambda1 + root) / 2.0, 1e-9);
  EXPECT_NEAR(q[1].real(), -1.0176, 1e-4);
}

TEST(PdLoop, StabilityBoundaryIsKpEqualsMinusC0) {
  for (double human_inertia : {0.0, 1e-3, 0.1}) {
    PdLoop loop = ism(human_inertia);
    const double c0 = loop.load_coefficient();
    loop.proportional_gain = -c0 * (1.0 - 1e-6);
    EXPECT_TRUE(continuous_stable(loop));
    EXPECT_TRUE(is_hurwitz(closed_loop_transfer(loop).denominator));
    EXPECT_LT(max_real(closed_loop_poles(loop)), 0.0);
    loop.proportional_gain = -c0 * (1.0 + 1e-6);
    EXPECT_FALSE(continuous_stable(loop));
    EXPECT_FALSE(is_hurwitz(closed_loop_transfer(loop).denominator));
    EXPECT_GT(max_real(closed_loop_poles(loop)), 0.0);
  }
  PdLoop no_damping = ism(0.0);
  no_damping.derivative_gain = 0.0;
  EXPECT_FALSE(continuous_stable(no_damping));
  no_damping.derivative_gain = -0.01;
  EXPECT_FALSE(continuous_stable(no_damping));
  EXPECT_GT(max_real(closed_loop_poles(no_damping)), 0.0);
}

TEST(PdLoop, PaperGainMarginOfSmIsMotorOverLoadInertia) {
  for (double human_inertia : {0.0, 1e-3, 1e-2, 1.0}) {
    EXPECT_NEAR(paper_gain_margin(sm(human_inertia)), 0.00041 / (0.00025 + human_inertia), 1e-15);
    EXPECT_NEAR(paper_gain_margin(ism(human_inertia)), ism(human_inertia).load_coefficient(),
                1e-15);
  }
}

TEST(PdLoop, ClassicalGainMarginIsWhereScaledGainsLoseStability) {
  for (double human_inertia : {0.0, 1e-2, 1.0}) {
    const PdLoop loop = sm(human_inertia);
    const double margin = classical_gain_margin(loop);
    EXPECT_NEAR(margin, loop.load_coefficient(), 1e-15);  // c0 / |k_p| with k_p = -1
    for (double factor : {1.0 - 1e-6, 1.0 + 1e-6}) {
      PdLoop scaled = loop;
      scaled.proportional_gain *= margin * factor;
      scaled.derivative_gain *= margin * factor;
      EXPECT_EQ(is_hurwitz(closed_loop_transfer(scaled).denominator), factor < 1.0);
    }
  }
  EXPECT_TRUE(std::isinf(classical_gain_margin(ism(0.01))));
  PdLoop undamped = sm(0.0);
  undamped.derivative_gain = 0.0;
  EXPECT_EQ(classical_gain_margin(undamped), 0.0);
}

TEST(PdLoop, DelayMarginPutsAClosedLoopPoleOnTheImaginaryAxis) {
  for (const PdLoop& loop : {sm(0.0), ism(0.0), sm(0.01), ism(1.0)}) {
    const CrossoverAnalysis a = crossover_analysis(loop);
    ASSERT_FALSE(a.crossovers.empty());
    const TransferFunction l = loop_transfer(loop);
    for (const GainCrossover& c : a.crossovers) {
      EXPECT_NEAR(std::abs(evaluate(l, {0.0, c.omega})), 1.0, 1e-12);
      EXPECT_NEAR(c.delay * c.omega, c.phase_margin, 1e-12);
      // (Jm/k) s^2 + c0 + (k_p + s k_d) e^(-s tau) = 0 at s = j omega.
      const Complex s{0.0, c.omega};
      const Complex characteristic =
          loop.motor_inertia / loop.spring_stiffness * s * s + loop.load_coefficient() +
          (loop.proportional_gain + s * loop.derivative_gain) * std::exp(-s * c.delay);
      EXPECT_NEAR(std::abs(characteristic), 0.0, 1e-9);
    }
    double smallest = kInf;
    for (const auto& c : a.crossovers) smallest = std::min(smallest, c.delay);
    EXPECT_DOUBLE_EQ(a.delay_margin, smallest);
  }
  PdLoop unstable = sm(0.0);
  unstable.proportional_gain = -3.0;
  EXPECT_EQ(crossover_analysis(unstable).delay_margin, 0.0);
}

TEST(PdLoop, SampledStateMatrixHasOneStatePerDelayedCommand) {
  EXPECT_EQ(sampled_state_matrix(ism(0.0), {3000.0, 0}).rows, 3u);
  EXPECT_EQ(sampled_state_matrix(ism(0.0), {3000.0, 4}).rows, 7u);
  EXPECT_EQ(sampled_state_matrix(ism(0.0), {3000.0, 4, DerivativeKind::kSampledRate}).rows, 6u);
}

TEST(PdLoop, SampledLoopApproachesTheContinuousOneAsTheRateGrows) {
  for (const PdLoop& loop : {ism(0.0), sm(1e-3), ism(0.1)}) {
    const double continuous = max_real(closed_loop_poles(loop));
    double previous_error = kInf;
    for (double rate : {3.0e3, 3.0e4, 3.0e5}) {
      for (DerivativeKind kind :
           {DerivativeKind::kBackwardDifference, DerivativeKind::kSampledRate}) {
        const SampledStability s = sampled_stability(loop, {rate, 0, kind});
        EXPECT_TRUE(s.stable);
        const double error = std::abs(s.decay_rate - continuous);
        if (kind == DerivativeKind::kBackwardDifference) {
          EXPECT_LT(error, previous_error) << rate;
          previous_error = error;
        }
        if (rate == 3.0e5) {
          EXPECT_LT(error, 0.01 * std::abs(continuous)) << rate;
        }
      }
    }
  }
}

TEST(PdLoop, SampledBoundaryAtKpEqualsMinusC0HoldsAtAnyRate) {
  // At z = 1 the zero-order-hold plant has the exact DC gain 1/c0 and the derivative vanishes,
  // so the slow real pole crosses the unit circle exactly where the continuous one crosses 0.
  for (double rate : {300.0, 3000.0}) {
    PdLoop loop = ism(0.01);
    const double c0 = loop.load_coefficient();
    loop.proportional_gain = -c0 * (1.0 - 1e-4);
    EXPECT_TRUE(sampled_stability(loop, {rate, 1}).stable) << rate;
    loop.proportional_gain = -c0 * (1.0 + 1e-4);
    EXPECT_FALSE(sampled_stability(loop, {rate, 1}).stable) << rate;
  }
}

TEST(PdLoop, EnoughActuationDelayDestabilisesAtTheContinuousDelayMargin) {
  const double rate = 3000.0;
  const double period = 1.0 / rate;
  for (const PdLoop& loop : {sm(0.0), ism(0.0), ism(1.0)}) {
    const double margin = crossover_analysis(loop).delay_margin;
    EXPECT_TRUE(sampled_stability(loop, {rate, 1}).stable);
    for (DerivativeKind kind :
         {DerivativeKind::kBackwardDifference, DerivativeKind::kSampledRate}) {
      int first_unstable = -1;
      for (int n = 0; n < 200 && first_unstable < 0; ++n) {
        if (!sampled_stability(loop, {rate, n, kind}).stable) first_unstable = n;
      }
      ASSERT_GT(first_unstable, 0);
      // The hold adds half a period of lag, the backward difference another half.
      const double extra = kind == DerivativeKind::kBackwardDifference ? 1.0 : 0.5;
      EXPECT_NEAR((first_unstable + extra) * period, margin, 1.2 * period);
    }
  }
}

TEST(PdLoop, SampledGainMarginOfSmIsSetByTheStaticLoopGain) {
  for (double human_inertia : {1e-3, 1e-2, 1.0}) {
    const PdLoop loop = sm(human_inertia);
    EXPECT_NEAR(sampled_gain_margin(loop, {3000.0, 1}), loop.load_coefficient(),
                1e-6 * loop.load_coefficient());
  }
  // k_p = 0: only the derivative path with its delay limits the gain.
  const double ism_margin = sampled_gain_margin(ism(0.0), {3000.0, 1});
  EXPECT_GT(ism_margin, 10.0);
  PdLoop scaled = ism(0.0);
  scaled.derivative_gain *= ism_margin * 0.999;
  EXPECT_TRUE(sampled_stability(scaled, {3000.0, 1}).stable);
  scaled.derivative_gain = ism(0.0).derivative_gain * ism_margin * 1.001;
  EXPECT_FALSE(sampled_stability(scaled, {3000.0, 1}).stable);
}

TEST(PdLoop, SweepShowsSmLosingMarginWithHumanInertiaAndIsmKeepingIt) {
  PdMarginSweepSettings settings;
  settings.points = 13;
  const auto sweep = pd_margin_sweep(settings);
  ASSERT_EQ(sweep.size(), 13u);
  EXPECT_NEAR(sweep.front().human_inertia, 1e-5, 1e-18);
  EXPECT_NEAR(sweep.back().human_inertia, 1.0, 1e-12);
  double ism_low = kInf;
  double ism_high = 0.0;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const PdMarginPoint& p = sweep[i];
    EXPECT_TRUE(p.sm.continuous_stable && p.sm.sampled.stable);
    EXPECT_TRUE(p.ism.continuous_stable && p.ism.sampled.stable);
    EXPECT_GE(p.ism.paper_gain_margin, 1.0);
    EXPECT_TRUE(std::isinf(p.ism.classical_gain_margin));
    ism_low = std::min(ism_low, p.ism.sampled_gain_margin);
    ism_high = std::max(ism_high, p.ism.sampled_gain_margin);
    if (i > 0) {
      EXPECT_LT(p.sm.paper_gain_margin, sweep[i - 1].sm.paper_gain_margin);
      EXPECT_LT(p.sm.sampled_gain_margin, sweep[i - 1].sm.sampled_gain_margin);
      // Once SM's poles are real (J_h above ~1e-3), the slow one creeps towards z = 1.
      if (p.human_inertia > 1e-3) {
        EXPECT_GT(p.sm.sampled.spectral_radius, sweep[i - 1].sm.sampled.spectral_radius);
      }
    }
    EXPECT_LT(p.ism.sampled.spectral_radius, 0.99);
  }
  const PdMarginPoint& heavy = sweep.back();
  EXPECT_LT(heavy.sm.paper_gain_margin, 1e-3);     // Jm / (Jl + 1)
  EXPECT_LT(heavy.sm.sampled_gain_margin, 1.001);  // a 0.1 % gain error destabilises
  EXPECT_GT(heavy.sm.dominant_pole_real, -0.02);   // a pole creeping to the origin
  EXPECT_GT(heavy.sm.sampled.spectral_radius, 1.0 - 1e-5);
  EXPECT_LT(heavy.ism.dominant_pole_real, -40.0);
  EXPECT_GT(ism_low, 10.0);
  EXPECT_LT(ism_high / ism_low, 1.1);  // independent of the human
}

TEST(PdLoop, InvalidParametersAreRejectedWithTheFieldName) {
  PdLoop loop;
  loop.motor_inertia = -1.0;
  try {
    (void)closed_loop_transfer(loop);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pd_loop.motor_inertia"), std::string::npos) << e.what();
  }
  loop = PdLoop{};
  loop.link_inertia = 0.0;
  EXPECT_THROW((void)continuous_stable(loop), ConfigError);
  EXPECT_THROW((void)sampled_state_matrix(PdLoop{}, {0.0, 1}), ConfigError);
  EXPECT_THROW((void)sampled_state_matrix(PdLoop{}, {3000.0, -1}), ConfigError);
  PdMarginSweepSettings settings;
  settings.max_human_inertia = 1e-6;
  EXPECT_THROW((void)pd_margin_sweep(settings), ConfigError);
  // The model's ranges are the declared ones of the plant (k up to 1e6 Nm/rad), not wider ones
  // of the analysis; the human inertia's is the human's (up to 10 kg m^2).
  auto error_of = [](const PdMarginSweepSettings& s) { return s.validate().value_or(""); };
  settings = PdMarginSweepSettings{};
  EXPECT_EQ(error_of(settings), "");
  settings.model.spring_stiffness = 2.0e6;
  EXPECT_NE(error_of(settings).find("sweep.model.spring_stiffness"), std::string::npos)
      << error_of(settings);
  settings = PdMarginSweepSettings{};
  settings.model.link_inertia = 20.0;
  EXPECT_NE(error_of(settings).find("sweep.model.link_inertia"), std::string::npos)
      << error_of(settings);
  settings = PdMarginSweepSettings{};
  settings.max_human_inertia = 20.0;
  EXPECT_NE(error_of(settings).find("sweep.max_human_inertia"), std::string::npos)
      << error_of(settings);
}

}  // namespace
}  // namespace seaforce
