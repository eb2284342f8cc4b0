#include "seaforce/analysis/boundary_dynamics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "seaforce/analysis/routh_hurwitz.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using Complex = std::complex<double>;

double max_real(const std::vector<Complex>& roots) {
  double m = -kInf;
  for (const auto& r : roots) m = std::max(m, r.real());
  return m;
}

BoundaryDynamics with(double psi, double kr) {
  BoundaryDynamics d;
  d.resonator_damping = psi;
  d.resonator_gain = kr;
  return d;
}

// The feedback form w' = eta - alpha w - beta r, r = R(s) w, with the error of the integral
// surface riding along: e'' + lambda1 e' + lambda2 e = w'. State [w, r, r', e, e'], RK4.
struct FeedbackForm {
  BoundaryDynamics d;
  using State = std::array<double, 5>;
  State derivative(const State& x, double eta) const {
    const double wr = d.omega_r();
    const double w_dot = eta - d.alpha() * x[0] - d.beta() * x[1];
    return {w_dot, x[2], wr * wr * x[0] - 2.0 * d.resonator_damping * wr * x[2] - wr * wr * x[1],
            x[4], w_dot - d.effective_lambda1() * x[4] - d.effective_lambda2() * x[3]};
  }
  void step(State& x, double eta, double h) const {
    const auto add = [](const State& a, const State& b, double f) {
      State r;
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + f * b[i];
      return r;
    };
    const State k1 = derivative(x, eta);
    const State k2 = derivative(add(x, k1, h / 2), eta);
    const State k3 = derivative(add(x, k2, h / 2), eta);
    const State k4 = derivative(add(x, k3, h), eta);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
  }
};

TEST(BoundaryDynamics, CoefficientsAreTheExpansionOfTheFeedbackLoop) {
  for (const BoundaryDynamics& d : {with(0.9, 0.2), with(0.05, 0.01), with(0.3, -0.02)}) {
    // (s + alpha) N(s) + beta wr^2, multiplied out by the polynomial code.
    const Polynomial n = resonator_notch(d).numerator;
    const Polynomial expected = add(multiply(Polynomial{{1.0, d.alpha()}}, n),
                                    Polynomial{{d.beta() * d.omega_r() * d.omega_r()}});
    const CubicCoefficients c = boundary_denominator(d);
    ASSERT_EQ(expected.coefficients.size(), 4u);
    EXPECT_NEAR(c.a, expected.coefficients[1], 1e-12 * c.a);
    EXPECT_NEAR(c.b, expected.coefficients[2], 1e-12 * c.b);
    EXPECT_NEAR(c.c, expected.coefficients[3], 1e-12 * std::abs(c.c));
  }
  // Table 2 / Section 5 values: alpha = 0.5 (1.04 / 0.00041) / 20.
  EXPECT_NEAR(BoundaryDynamics{}.alpha(), 0.5 * 1.040 / 0.00041 / 20.0, 1e-12);
  EXPECT_NEAR(BoundaryDynamics{}.beta(), 0.5 * 1.040 / 0.00041 * 0.2, 1e-12);
}

TEST(BoundaryDynamics, TransferFunctionsMatchATimeDomainSimulationOfTheFeedbackForm) {
  for (const BoundaryDynamics& d : {with(0.9, 0.2), with(0.1, 0.02)}) {
    const double sample_time = 1.0e-4;
    const int substeps = 10;
    const int samples = 5000;  // 0.5 s
    std::vector<double> eta(samples);
    for (int k = 0; k < samples; ++k) {
      const double t = k * sample_time;
      eta[k] = 100.0 * std::sin(2.0 * kPi * 4.0 * t) + 40.0 * std::sin(2.0 * kPi * 17.0 * t) +
               (t > 0.2 ? 30.0 : 0.0);
    }
    const std::vector<double> w = simulate(boundary_transfer(d), eta, sample_time);
    const std::vector<double> e = simulate(boundary_error_transfer(d), eta, sample_time);

    FeedbackForm form{d};
    FeedbackForm::State x{};
    double w_scale = 0.0;
    double e_scale = 0.0;
    double w_error = 0.0;
    double e_error = 0.0;
    for (int k = 0; k < samples; ++k) {
      w_error = std::max(w_error, std::abs(x[0] - w[k]));
      e_error = std::max(e_error, std::abs(x[3] - e[k]));
      w_scale = std::max(w_scale, std::abs(w[k]));
      e_scale = std::max(e_scale, std::abs(e[k]));
      for (int j = 0; j < substeps; ++j) form.step(x, eta[k], sample_time / substeps);
    }
    EXPECT_GT(w_scale, 0.1);
    EXPECT_LT(w_error, 1e-8 * w_scale);
    EXPECT_LT(e_error, 1e-8 * e_scale);
  }
}

TEST(BoundaryDynamics, IlaIsTheLimitWithoutResonator) {
  const BoundaryDynamics d = with(0.9, 0.0);
  const TransferFunction full = boundary_transfer(d);
  const TransferFunction ila = ila_boundary_transfer(d);
  for (double w : log_grid(0.1, 1.0e4, 60)) {
    const Complex expected = 1.0 / Complex{d.alpha(), w};
    EXPECT_NEAR(std::abs(evaluate(full, {0.0, w}) - expected), 0.0, 1e-12 * std::abs(expected));
    EXPECT_NEAR(std::abs(evaluate(ila, {0.0, w}) - expected), 0.0, 1e-15);
  }
  // One pole of the cubic is -alpha; the other two cancel the notch zeros.
  const auto p = poles(full);
  const auto z = zeros(full);
  double closest = kInf;
  for (const auto& r : p) closest = std::min(closest, std::abs(r + d.alpha()));
  EXPECT_LT(closest, 1e-9 * d.alpha());
  ASSERT_EQ(z.size(), 2u);
  for (const auto& zero : z) {
    double nearest = kInf;
    for (const auto& r : p) nearest = std::min(nearest, std::abs(r - zero));
    EXPECT_LT(nearest, 1e-9 * std::abs(zero));
  }
  const ResonanceGain g = error_gain_at_resonance(d);
  EXPECT_NEAR(g.relative, 1.0, 1e-12);
}

TEST(BoundaryDynamics, RouthBoundOnTheResonatorGainSeparatesStableFromUnstable) {
  for (double psi : {0.02, 0.1, 0.5, 0.9, 1.5}) {
    const ResonatorGainBound bound = resonator_gain_bound(with(psi, 0.0));
    const double d = 1e-6;
    const BoundaryDynamics below = with(psi, bound.upper * (1.0 - d));
    const BoundaryDynamics above = with(psi, bound.upper * (1.0 + d));
    EXPECT_TRUE(boundary_stable(below)) << psi;
    EXPECT_LT(max_real(poles(boundary_transfer(below))), 0.0) << psi;
    EXPECT_FALSE(boundary_stable(above)) << psi;
    EXPECT_GT(max_real(poles(boundary_transfer(above))), 0.0) << psi;
    // At the bound a b = c: a pole pair sits on the axis at +-j sqrt(b).
    const CubicCoefficients c = boundary_denominator(with(psi, bound.upper));
    EXPECT_NEAR(c.a * c.b, c.c, 1e-12 * c.c) << psi;

    EXPECT_DOUBLE_EQ(bound.lower, -1.0 / 20.0);
    EXPECT_TRUE(boundary_stable(with(psi, bound.lower * (1.0 - d))));
    EXPECT_FALSE(boundary_stable(with(psi, bound.lower * (1.0 + d))));
  }
}

TEST(BoundaryDynamics, ResonatorGainBoundShrinksInProportionToTheDamping) {
  // For psi -> 0 the bound tends to 2 psi (alpha^2 + wr^2) / (wr g k/Jm).
  const BoundaryDynamics d;
  const double wr = d.omega_r();
  const double slope = 2.0 * (d.alpha() * d.alpha() + wr * wr) / (wr * d.beta() / d.resonator_gain);
  for (double psi : {1e-3, 1e-2}) {
    EXPECT_NEAR(resonator_gain_bound(with(psi, 0.0)).upper / (psi * slope), 1.0, 5.0 * psi);
  }
}

TEST(BoundaryDynamics, NotchDepthIsTwoPsiOmegaSquared) {
  for (double psi : {0.01, 0.2, 0.9}) {
    const BoundaryDynamics d = with(psi, 0.1);
    const double wr = d.omega_r();
    EXPECT_NEAR(notch_depth(d), 2.0 * psi * wr * wr, 1e-12);
    EXPECT_NEAR(std::abs(evaluate(resonator_notch(d), {0.0, wr})), notch_depth(d),
                1e-10 * notch_depth(d));
    const Complex den = evaluate(boundary_transfer(d).denominator, {0.0, wr});
    EXPECT_NEAR(std::abs(evaluate(boundary_transfer(d), {0.0, wr})), notch_depth(d) / std::abs(den),
                1e-12);
  }
}

TEST(BoundaryDynamics, ErrorGainAtResonanceMatchesTheClosedForm) {
  // relative = |(j wr + alpha) N(j wr)| / |(j wr + alpha) N(j wr) + beta wr^2|
  //          = 2 psi |alpha + j wr| / |2 psi (j alpha - wr) + beta|.
  for (const BoundaryDynamics& d : {with(0.9, 0.2), with(0.05, 0.01), with(0.3, 0.1)}) {
    const double psi = d.resonator_damping;
    const double wr = d.omega_r();
    const double expected = 2.0 * psi * std::hypot(d.alpha(), wr) /
                            std::hypot(d.beta() - 2.0 * psi * wr, 2.0 * psi * d.alpha());
    const ResonanceGain g = error_gain_at_resonance(d);
    EXPECT_NEAR(g.relative, expected, 1e-12 * expected);
    EXPECT_NEAR(g.ilar, std::abs(evaluate(boundary_error_transfer(d), {0.0, wr})), 1e-15);
  }
}

TEST(BoundaryDynamics, ResonatorHelpsAtItsFrequencyOnlyAboveTheBreakEvenGain) {
  for (double psi : {0.05, 0.3, 0.9}) {
    const double break_even = resonator_break_even_gain(with(psi, 0.0));
    EXPECT_NEAR(break_even * 0.5 * 1.040 / 0.00041, 4.0 * psi * 2.0 * kPi * 4.0, 1e-9);
    EXPECT_LT(break_even, resonator_gain_bound(with(psi, 0.0)).upper);
    EXPECT_GT(error_gain_at_resonance(with(psi, 0.5 * break_even)).relative, 1.0) << psi;
    EXPECT_NEAR(error_gain_at_resonance(with(psi, break_even)).relative, 1.0, 1e-12) << psi;
    EXPECT_LT(error_gain_at_resonance(with(psi, 2.0 * break_even)).relative, 1.0) << psi;
  }
  // The defaults (psi = 0.9, k_r = 0.2) are above it: the error at 4 Hz roughly halves.
  EXPECT_LT(error_gain_at_resonance(BoundaryDynamics{}).relative, 0.6);
}

TEST(BoundaryDynamics, SweepFlagsStabilityAndShowsWhereTheResonatorHelps) {
  const std::vector<double> psi{0.05, 0.2, 0.9};
  const std::vector<double> kr{0.0, 0.01, 0.1, 0.3, 1.0};
  const auto sweep = boundary_sweep(BoundaryDynamics{}, psi, kr);
  ASSERT_EQ(sweep.size(), psi.size() * kr.size());
  for (const BoundarySweepPoint& p : sweep) {
    EXPECT_EQ(p.stable, p.resonator_gain < p.gain_bound)
        << p.resonator_damping << " " << p.resonator_gain;
    if (p.resonator_gain == 0.0) {
      EXPECT_NEAR(p.at_resonance.relative, 1.0, 1e-12);
      EXPECT_NEAR(p.relative_peak, 1.0, 1e-9);
    } else if (p.stable) {
      EXPECT_EQ(p.at_resonance.relative<1.0, p.resonator_gain> p.break_even_gain);
      EXPECT_GT(p.relative_peak, 0.0);
    } else {
      EXPECT_TRUE(std::isnan(p.relative_peak));
    }
  }
  // psi outermost.
  EXPECT_EQ(sweep[0].resonator_damping, 0.05);
  EXPECT_EQ(sweep[kr.size()].resonator_damping, 0.2);
}

TEST(BoundaryDynamics, BuiltFromAControllerConfiguration) {
  ControllerConfig config;
  config.set_kind(ControllerKind::kIlar);
  const BoundaryDynamics d = boundary_dynamics_from(config);
  const auto& p = config.parameters<IntegralSlidingModeController::Parameters>();
  EXPECT_EQ(d.switching_gain, p.switching_gain);
  EXPECT_EQ(d.boundary_layer, p.boundary_layer);
  EXPECT_EQ(d.resonator_gain, p.resonator.gain);
  EXPECT_NEAR(d.effective_lambda1(), 2.0 * std::sqrt(1.040 / 0.00041), 1e-12);
  EXPECT_NEAR(d.effective_lambda2(), 1.040 / 0.00041, 1e-12);
  config.set_kind(ControllerKind::kIla);
  EXPECT_EQ(boundary_dynamics_from(config).resonator_gain, 0.0);

  BoundaryDynamics bad;
  bad.boundary_layer = 0.0;
  try {
    (void)boundary_transfer(bad);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary.boundary_layer"), std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
