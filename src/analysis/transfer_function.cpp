#include "seaforce/analysis/transfer_function.hpp"

#include <cmath>

#include "eigen_bridge.hpp"
#include "seaforce/analysis/routh_hurwitz.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {

std::complex<double> evaluate(const TransferFunction& g, std::complex<double> s) {
  return evaluate(g.numerator, s) / evaluate(g.denominator, s);
}

FrequencyPoint frequency_response(const TransferFunction& g, double omega) {
  const std::complex<double> value = evaluate(g, {0.0, omega});
  FrequencyPoint point;
  point.omega = omega;
  point.magnitude = std::abs(value);
  point.magnitude_db = 20.0 * std::log10(point.magnitude);
  point.phase = std::arg(value);
  return point;
}

std::vector<FrequencyPoint> bode(const TransferFunction& g, std::span<const double> omega) {
  std::vector<FrequencyPoint> points;
  points.reserve(omega.size());
  for (double w : omega) {
    FrequencyPoint p = frequency_response(g, w);
    if (!points.empty()) {
      // Unwrap: keep the phase within pi of its neighbour.
      const double previous = points.back().phase;
      p.phase += 2.0 * kPi * std::round((previous - p.phase) / (2.0 * kPi));
    }
    points.push_back(p);
  }
  return points;
}

std::vector<double> log_grid(double lo, double hi, std::size_t n) {
  Validator v("log_grid");
  v.positive("lo", lo, kInf)
      .positive("hi", hi, kInf)
      .in_range_int("n", static_cast<long long>(n), 2, 100000000);
  v.require(hi >= lo, "hi", "must not be below lo");
  v.throw_if_invalid();
  std::vector<double> grid(n);
  const double step = std::log(hi / lo) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) grid[i] = lo * std::exp(step * static_cast<double>(i));
  grid.back() = hi;
  return grid;
}

std::vector<std::complex<double>> poles(const TransferFunction& g) { return roots(g.denominator); }

std::vector<std::complex<double>> zeros(const TransferFunction& g) {
  if (g.numerator.is_zero()) return {};
  return roots(g.numerator);
}

bool is_stable(const TransferFunction& g) { return is_hurwitz(g.denominator); }

double dc_gain(const TransferFunction& g) {
  const double den = evaluate(g.denominator, 0.0);
  const double num = evaluate(g.numerator, 0.0);
  if (den == 0.0) return num == 0.0 ? kNaN : std::copysign(kInf, num);
  return num / den;
}

TransferFunction series(const TransferFunction& g1, const TransferFunction& g2) {
  return {multiply(g1.numerator, g2.numerator), multiply(g1.denominator, g2.denominator)};
}

TransferFunction unity_feedback(const TransferFunction& loop) {
  return {trim(loop.numerator), add(loop.denominator, loop.numerator)};
}

StateSpace realize(const TransferFunction& g) {
  if (g.denominator.is_zero()) throw ConfigError("realize: the denominator is zero");
  const std::vector<double> den = trim(g.denominator).coefficients;
  const std::size_t n = den.size() - 1;
  const std::vector<double> num_trimmed = trim(g.numerator).coefficients;
  if (!g.numerator.is_zero() && num_trimmed.size() > den.size()) {
    throw ConfigError("realize: improper transfer function (numerator degree " +
                      std::to_string(num_trimmed.size() - 1) + " > denominator degree " +
                      std::to_string(n) + ")");
  }
  // Monic denominator s^n + a1 s^(n-1) + ... + an, numerator padded to n + 1 coefficients.
  const double lead = den[0];
  std::vector<double> a(n + 1), b(n + 1, 0.0);
  for (std::size_t i = 0; i <= n; ++i) a[i] = den[i] / lead;
  for (std::size_t i = 0; i < num_trimmed.size(); ++i) {
    b[n + 1 - num_trimmed.size() + i] = num_trimmed[i] / lead;
  }

  StateSpace ss;
  ss.a = DenseMatrix::zeros(n, n);
  ss.b.assign(n, 0.0);
  ss.c.assign(n, 0.0);
  ss.d = b[0];
  if (n == 0) return ss;
  // States x1 .. xn with x_i' = x_(i+1) and xn' = -an x1 - ... - a1 xn + u; y = sum of the
  // strictly proper part's coefficients times the states, plus d u.
  for (std::size_t i = 0; i + 1 < n; ++i) ss.a(i, i + 1) = 1.0;
  for (std::size_t j = 0; j < n; ++j) ss.a(n - 1, j) = -a[n - j];
  ss.b[n - 1] = 1.0;
  for (std::size_t j = 0; j < n; ++j) ss.c[j] = b[n - j] - b[0] * a[n - j];

  // Balance: x = D x~ gives A~ = D^-1 A D, B~ = D^-1 B, C~ = C D. The canonical form of a
  // denominator whose coefficients span many decades (s^0 of the fifth-order eta -> e of
  // Eq. (25) is ~1e9) is otherwise too ill-conditioned for an accurate exponential.
  Eigen::MatrixXd balanced = detail::to_eigen(ss.a);
  const Eigen::VectorXd d = detail::balance(balanced);
  ss.a = detail::from_eigen(balanced);
  for (std::size_t i = 0; i < n; ++i) {
    ss.b[i] /= d(static_cast<Eigen::Index>(i));
    ss.c[i] *= d(static_cast<Eigen::Index>(i));
  }
  return ss;
}

TimeResponse step_response(const TransferFunction& g, double duration, double sample_time) {
  Validator v("step_response");
  v.in_range("duration", duration, 0.0, 1.0e9, "s")
      .positive("sample_time", sample_time, 1.0e6, "s");
  v.throw_if_invalid();
  const auto steps = static_cast<std::size_t>(std::llround(duration / sample_time));
  v.in_range_int("samples", static_cast<long long>(steps), 0, 100000000).throw_if_invalid();
  const std::vector<double> input(steps + 1, 1.0);
  TimeResponse response;
  response.value = simulate(g, input, sample_time);
  response.time.resize(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) response.time[k] = static_cast<double>(k) * sample_time;
  return response;
}

std::vector<double> simulate(const TransferFunction& g, std::span<const double> input,
                             double sample_time) {
  return simulate(discretize_zoh(realize(g), sample_time), input);
}

}  // namespace seaforce
