#pragma once
/// A continuous-time SISO transfer function G(s) = N(s) / D(s), with the classical tools used by
/// the loop analyses: evaluation at s = j omega, poles and zeros, Bode sampling, stability by
/// Routh-Hurwitz, a state-space realisation, and time responses computed on that realisation by
/// exact zero-order-hold discretisation (no numerical integration error for piecewise-constant
/// inputs such as a step).
///
///   TransferFunction g{{{1.0}}, {{1.0, 2.0 * 0.7 * 10.0, 100.0}}};  // 1 / (s^2 + 14 s + 100)
///   FrequencyPoint p = frequency_response(g, 10.0);
///   TimeResponse step = step_response(g, 1.0, 1e-3);

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "seaforce/analysis/polynomial.hpp"
#include "seaforce/analysis/state_space.hpp"

namespace seaforce {

struct TransferFunction {
  Polynomial numerator;    ///< N(s), descending powers
  Polynomial denominator;  ///< D(s), descending powers
};

/// G(s). Division by zero gives the IEEE result (infinite or NaN parts).
[[nodiscard]] std::complex<double> evaluate(const TransferFunction& g, std::complex<double> s);

/// G(j omega) in polar form.
struct FrequencyPoint {
  double omega = 0.0;         ///< [rad/s]
  double magnitude = 0.0;     ///< |G(j omega)| [-] (in the units of output over input)
  double magnitude_db = 0.0;  ///< 20 log10 |G| [dB]
  double phase = 0.0;         ///< arg G(j omega) [rad], in (-pi, pi] for a single point
};
[[nodiscard]] FrequencyPoint frequency_response(const TransferFunction& g, double omega);

/// Frequency response on a grid; the phase is unwrapped along the grid (steps of more than pi
/// between neighbours are taken as wraps), starting from the principal value at omega[0].
[[nodiscard]] std::vector<FrequencyPoint> bode(const TransferFunction& g,
                                               std::span<const double> omega);

/// n points spaced logarithmically from lo to hi inclusive (lo, hi > 0; n >= 2).
[[nodiscard]] std::vector<double> log_grid(double lo, double hi, std::size_t n);

[[nodiscard]] std::vector<std::complex<double>> poles(const TransferFunction& g);
[[nodiscard]] std::vector<std::complex<double>> zeros(const TransferFunction& g);

/// Bounded-input bounded-output stable: the denominator is Hurwitz (Routh-Hurwitz). Common
/// factors of N and D are not cancelled, so a hidden unstable mode counts as unstable.
[[nodiscard]] bool is_stable(const TransferFunction& g);

/// G(0) = N(0) / D(0) (infinite for a pole at the origin).
[[nodiscard]] double dc_gain(const TransferFunction& g);

/// G1 G2.
[[nodiscard]] TransferFunction series(const TransferFunction& g1, const TransferFunction& g2);
/// The unity negative feedback loop L / (1 + L) around a loop gain L = N / D: N / (D + N).
[[nodiscard]] TransferFunction unity_feedback(const TransferFunction& loop);

/// A realisation of order degree(D): the controllable canonical form, balanced by a diagonal
/// similarity with power-of-two entries (so the states are scaled copies of the canonical ones)
/// to keep the exponential of ill-conditioned companion matrices accurate. Throws ConfigError
/// when G is improper (degree N > degree D) or D is zero.
[[nodiscard]] StateSpace realize(const TransferFunction& g);

struct TimeResponse {
  std::vector<double> time;   ///< t_k = k T [s]
  std::vector<double> value;  ///< y(t_k)
};

/// The unit step response at t = 0, T, ..., round(duration / T) T, from rest; exact at the
/// samples (step held constant).
[[nodiscard]] TimeResponse step_response(const TransferFunction& g, double duration,
                                         double sample_time);

/// y[n] for an input held constant over each period T, from rest.
[[nodiscard]] std::vector<double> simulate(const TransferFunction& g, std::span<const double> input,
                                           double sample_time);

}  // namespace seaforce
