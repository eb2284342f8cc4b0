#include "seaforce/analysis/boundary_dynamics.hpp"

#include <cmath>

#include "seaforce/analysis/routh_hurwitz.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

// Derivation of Eq. (25) (ERRATA 5), checked numerically in boundary_dynamics_test.cpp.
//
// Plant (10) with its sign corrected (ERRATA 1): (Jm/k) tau_s'' + tau_s = tau_m - Jm theta_h''.
// With e = tau_s - tau_d and w = e' + lambda1 e + lambda2 int(e) (18):
//   w' = e'' + lambda1 e' + lambda2 e
//      = (k/Jm) (tau_m - tau_s - Jm theta_h'') - tau_d'' + lambda1 e' + lambda2 e.
// tau_m = tau_eq - g h(w), where tau_eq (19) (which adds + Jm theta_h''-hat) makes the right
// side zero up to a residual eta (23): w' = eta - g (k/Jm) h(w). Note the k/Jm that the
// printed Eq. (24) drops, and its minus sign on the resonator term. Inside the boundary
// h(w) = w / Phi + k_r R(s) w (21):
//   s w = eta - alpha w - beta R w,   alpha = g (k/Jm) / Phi,   beta = g (k/Jm) k_r.
// Multiply by N(s) = s^2 + 2 psi wr s + wr^2, with R = wr^2 / N:
//   [(s + alpha) N(s) + beta wr^2] w = N(s) eta,
//   (s + alpha) N(s) + beta wr^2 = s^3 + (alpha + 2 psi wr) s^2 + (wr^2 + 2 psi wr alpha) s
//                                  + wr^2 (alpha + beta).
// So a = alpha + 2 psi wr, b = wr^2 + 2 psi wr alpha, c = wr^2 (alpha + beta); k_r = 0 leaves
// (s + alpha) N(s), i.e. 1 / (s + alpha) after the common factor cancels.
//
// Routh-Hurwitz for s^3 + a s^2 + b s + c: a, b, c > 0 and a b > c. With alpha, psi, wr > 0,
// a and b are positive; c > 0 is beta > -alpha, i.e. k_r > -1/Phi; and
//   a b - c = 2 psi wr alpha^2 + 4 psi^2 wr^2 alpha + 2 psi wr^3 - wr^2 beta > 0
//   <=>  beta < 2 psi (alpha^2 + 2 psi wr alpha + wr^2) / wr.
//
// ILAR against ILA at wr: the factor s / (s^2 + lambda1 s + lambda2) is common, and
// N(j wr) = j 2 psi wr^2, so
//   e_ILAR / e_ILA = (j wr + alpha) N / ((j wr + alpha) N + beta wr^2)
//                  = 2 psi (alpha + j wr) / (beta - 2 psi wr + j 2 psi alpha),
// whose magnitude is below one iff (beta - 2 psi wr)^2 > (2 psi wr)^2: beta > 4 psi wr.

namespace {

void require_valid(const BoundaryDynamics& d) {
  if (auto error = d.validate()) throw ConfigError(*error);
}

// |s / (s^2 + lambda1 s + lambda2)| at s = j omega: the map from w to e.
double surface_to_error_gain(const BoundaryDynamics& d, double omega) {
  const std::complex<double> s{0.0, omega};
  return std::abs(s / (s * s + d.effective_lambda1() * s + d.effective_lambda2()));
}

// ILA's |eta -> e|, from the reduced 1 / (s + alpha), well defined even where N(j omega) = 0.
double ila_error_gain(const BoundaryDynamics& d, double omega) {
  return surface_to_error_gain(d, omega) / std::abs(std::complex<double>{d.alpha(), omega});
}

double ilar_error_gain(const BoundaryDynamics& d, double omega) {
  return surface_to_error_gain(d, omega) * std::abs(evaluate(boundary_transfer(d), {0.0, omega}));
}

}  // namespace

double BoundaryDynamics::effective_lambda1() const noexcept {
  return std::isnan(lambda1) ? 2.0 * std::sqrt(spring_stiffness / motor_inertia) : lambda1;
}

double BoundaryDynamics::effective_lambda2() const noexcept {
  return std::isnan(lambda2) ? spring_stiffness / motor_inertia : lambda2;
}

std::optional<std::string> BoundaryDynamics::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("switching_gain", switching_gain, 1.0e6, "Nm")
      .positive("boundary_layer", boundary_layer, 1.0e9, "Nm/s")
      .positive("spring_stiffness", spring_stiffness, 1.0e9, "Nm/rad")
      .positive("motor_inertia", motor_inertia, 1.0e6, "kg m^2")
      .positive("resonator_frequency", resonator_frequency, 1.0e6, "Hz")
      .in_range("resonator_damping", resonator_damping, 0.0, 100.0)
      .in_range("resonator_gain", resonator_gain, -1.0e9, 1.0e9, "s/Nm");
  if (!std::isnan(lambda1)) v.positive("lambda1", lambda1, 1.0e9, "rad/s");
  if (!std::isnan(lambda2)) v.positive("lambda2", lambda2, 1.0e12, "rad^2/s^2");
  return v.error();
}

BoundaryDynamics boundary_dynamics_from(const ControllerConfig& config) {
  const auto* p = std::get_if<IntegralSlidingModeController::Parameters>(&config.law());
  if (p == nullptr || p->boundary == BoundaryKind::kSign) {
    throw ConfigError("controller.kind = " + std::string(to_string(config.kind())) +
                      ": only ila and ilar have a linear boundary layer");
  }
  BoundaryDynamics d;
  d.switching_gain = p->switching_gain;
  d.boundary_layer = p->boundary_layer;
  d.spring_stiffness = p->nominal.spring_stiffness;
  d.motor_inertia = p->nominal.motor_inertia;
  // ILA holds the resonator's preset values without using them.
  d.resonator_frequency = p->resonator.frequency;
  d.resonator_damping = p->resonator.damping;
  d.resonator_gain = p->boundary == BoundaryKind::kLinearResonator ? p->resonator.gain : 0.0;
  d.lambda1 = p->lambda1;
  d.lambda2 = p->lambda2;
  return d;
}

CubicCoefficients boundary_denominator(const BoundaryDynamics& d) {
  require_valid(d);
  const double wr = d.omega_r();
  const double psi = d.resonator_damping;
  const double alpha = d.alpha();
  return {alpha + 2.0 * psi * wr, wr * wr + 2.0 * psi * wr * alpha, wr * wr * (alpha + d.beta())};
}

TransferFunction resonator_notch(const BoundaryDynamics& d) {
  require_valid(d);
  const double wr = d.omega_r();
  return {Polynomial{{1.0, 2.0 * d.resonator_damping * wr, wr * wr}}, Polynomial{{1.0}}};
}

TransferFunction boundary_transfer(const BoundaryDynamics& d) {
  const CubicCoefficients k = boundary_denominator(d);
  return {resonator_notch(d).numerator, Polynomial{{1.0, k.a, k.b, k.c}}};
}

TransferFunction ila_boundary_transfer(const BoundaryDynamics& d) {
  require_valid(d);
  return {Polynomial{{1.0}}, Polynomial{{1.0, d.alpha()}}};
}

double notch_depth(const BoundaryDynamics& d) {
  require_valid(d);
  const double wr = d.omega_r();
  return 2.0 * d.resonator_damping * wr * wr;
}

TransferFunction boundary_error_transfer(const BoundaryDynamics& d) {
  const TransferFunction w = boundary_transfer(d);
  const Polynomial surface{{1.0, d.effective_lambda1(), d.effective_lambda2()}};
  return {multiply(Polynomial{{1.0, 0.0}}, w.numerator), multiply(surface, w.denominator)};
}

ResonatorGainBound resonator_gain_bound(const BoundaryDynamics& d) {
  require_valid(d);
  const double wr = d.omega_r();
  const double psi = d.resonator_damping;
  const double alpha = d.alpha();
  const double beta_per_gain = d.switching_gain * d.spring_stiffness / d.motor_inertia;
  const double beta_max = 2.0 * psi * (alpha * alpha + 2.0 * psi * wr * alpha + wr * wr) / wr;
  return {-1.0 / d.boundary_layer, beta_max / beta_per_gain};
}

bool boundary_stable(const BoundaryDynamics& d) {
  return is_hurwitz(boundary_transfer(d).denominator);
}

double resonator_break_even_gain(const BoundaryDynamics& d) {
  require_valid(d);
  return 4.0 * d.resonator_damping * d.omega_r() /
         (d.switching_gain * d.spring_stiffness / d.motor_inertia);
}

ResonanceGain error_gain_at_resonance(const BoundaryDynamics& d) {
  require_valid(d);
  const double wr = d.omega_r();
  ResonanceGain g;
  g.ilar = ilar_error_gain(d, wr);
  g.ila = ila_error_gain(d, wr);
  g.relative = g.ilar / g.ila;
  return g;
}

std::vector<BoundarySweepPoint> boundary_sweep(const BoundaryDynamics& base,
                                               std::span<const double> resonator_damping,
                                               std::span<const double> resonator_gain,
                                               const BoundarySweepSettings& settings) {
  require_valid(base);
  Validator v("boundary_sweep");
  v.positive("min_frequency", settings.min_frequency, 1.0e6, "Hz")
      .positive("max_frequency", settings.max_frequency, 1.0e6, "Hz")
      .in_range_int("points", static_cast<long long>(settings.points), 2, 1000000)
      .throw_if_invalid();
  const std::vector<double> frequencies =
      log_grid(settings.min_frequency, settings.max_frequency, settings.points);

  // ILA's peak does not depend on psi or k_r.
  double ila_peak = 0.0;
  for (double f : frequencies) ila_peak = std::max(ila_peak, ila_error_gain(base, 2.0 * kPi * f));

  std::vector<BoundarySweepPoint> sweep;
  sweep.reserve(resonator_damping.size() * resonator_gain.size());
  for (double psi : resonator_damping) {
    for (double kr : resonator_gain) {
      BoundaryDynamics d = base;
      d.resonator_damping = psi;
      d.resonator_gain = kr;
      require_valid(d);
      BoundarySweepPoint point;
      point.resonator_damping = psi;
      point.resonator_gain = kr;
      point.gain_bound = resonator_gain_bound(d).upper;
      point.break_even_gain = resonator_break_even_gain(d);
      point.stable = boundary_stable(d);
      point.at_resonance = error_gain_at_resonance(d);
      if (point.stable) {
        double peak = 0.0;
        for (double f : frequencies) {
          const double gain = ilar_error_gain(d, 2.0 * kPi * f);
          if (gain > peak) {
            peak = gain;
            point.peak_frequency = f;
          }
        }
        point.relative_peak = peak / ila_peak;
      }
      sweep.push_back(point);
    }
  }
  return sweep;
}

}  // namespace seaforce
