#include "seaforce/analysis/polynomial.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "eigen_bridge.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

namespace {

std::size_t first_nonzero(const std::vector<double>& c) {
  std::size_t i = 0;
  while (i < c.size() && c[i] == 0.0) ++i;
  return i;
}

void check_finite(const Polynomial& p, const char* what) {
  for (double c : p.coefficients) {
    if (!is_finite(c)) throw ConfigError(std::string(what) + ": non-finite polynomial coefficient");
  }
}

}  // namespace

std::size_t Polynomial::degree() const noexcept {
  const std::size_t i = first_nonzero(coefficients);
  return i >= coefficients.size() ? 0 : coefficients.size() - 1 - i;
}

bool Polynomial::is_zero() const noexcept {
  return first_nonzero(coefficients) >= coefficients.size();
}

double Polynomial::leading_coefficient() const noexcept {
  const std::size_t i = first_nonzero(coefficients);
  return i >= coefficients.size() ? 0.0 : coefficients[i];
}

Polynomial trim(const Polynomial& p) {
  const std::size_t i = first_nonzero(p.coefficients);
  if (i >= p.coefficients.size()) return Polynomial{{0.0}};
  return Polynomial{
      {p.coefficients.begin() + static_cast<std::ptrdiff_t>(i), p.coefficients.end()}};
}

std::complex<double> evaluate(const Polynomial& p, std::complex<double> s) {
  std::complex<double> value = 0.0;
  for (double c : p.coefficients) value = value * s + c;
  return value;
}

double evaluate(const Polynomial& p, double s) {
  double value = 0.0;
  for (double c : p.coefficients) value = value * s + c;
  return value;
}

Polynomial add(const Polynomial& a, const Polynomial& b) {
  // Align the constant terms: descending storage means padding at the front.
  const std::size_t n = std::max(a.coefficients.size(), b.coefficients.size());
  std::vector<double> sum(n, 0.0);
  for (std::size_t i = 0; i < a.coefficients.size(); ++i) {
    sum[n - a.coefficients.size() + i] += a.coefficients[i];
  }
  for (std::size_t i = 0; i < b.coefficients.size(); ++i) {
    sum[n - b.coefficients.size() + i] += b.coefficients[i];
  }
  return trim(Polynomial{std::move(sum)});
}

Polynomial multiply(const Polynomial& a, const Polynomial& b) {
  if (a.coefficients.empty() || b.coefficients.empty()) return Polynomial{{0.0}};
  std::vector<double> product(a.coefficients.size() + b.coefficients.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.coefficients.size(); ++i) {
    for (std::size_t j = 0; j < b.coefficients.size(); ++j) {
      product[i + j] += a.coefficients[i] * b.coefficients[j];
    }
  }
  return trim(Polynomial{std::move(product)});
}

Polynomial scale(const Polynomial& p, double factor) {
  Polynomial out = p;
  for (double& c : out.coefficients) c *= factor;
  return trim(out);
}

Polynomial derivative(const Polynomial& p) {
  const Polynomial t = trim(p);
  const std::size_t n = t.coefficients.size() - 1;  // degree
  if (n == 0) return Polynomial{{0.0}};
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = t.coefficients[i] * static_cast<double>(n - i);
  return Polynomial{std::move(d)};
}

Polynomial from_roots(std::span<const std::complex<double>> roots, double leading) {
  std::vector<std::complex<double>> c{leading};
  for (const auto& r : roots) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= r * c[i - 1];
  }
  Polynomial p;
  p.coefficients.reserve(c.size());
  for (const auto& x : c) p.coefficients.push_back(x.real());
  return p;
}

std::vector<std::complex<double>> roots(const Polynomial& p) {
  check_finite(p, "roots");
  if (p.is_zero()) throw ConfigError("roots: the zero polynomial has no finite set of roots");
  const Polynomial t = trim(p);
  const std::size_t n = t.coefficients.size() - 1;
  if (n == 0) return {};
  const double lead = t.coefficients[0];
  std::vector<std::complex<double>> result;
  if (n == 1) {
    result.emplace_back(-t.coefficients[1] / lead, 0.0);
    return result;
  }
  // Companion matrix of the monic polynomial: its characteristic polynomial is p / lead.
  const auto size = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(size, size);
  for (Eigen::Index j = 0; j < size; ++j) {
    companion(0, j) = -t.coefficients[static_cast<std::size_t>(j) + 1] / lead;
  }
  for (Eigen::Index i = 1; i < size; ++i) companion(i, i - 1) = 1.0;
  (void)detail::balance(companion);
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  if (solver.info() != Eigen::Success) throw ConfigError("roots: the eigenvalue solver failed");
  result.assign(solver.eigenvalues().begin(), solver.eigenvalues().end());

  // Two guarded Newton steps on the original polynomial polish rounding from the eigensolver.
  const Polynomial dp = derivative(t);
  for (auto& r : result) {
    for (int step = 0; step < 2; ++step) {
      const std::complex<double> value = evaluate(t, r);
      const std::complex<double> slope = evaluate(dp, r);
      if (std::abs(slope) == 0.0) break;
      const std::complex<double> candidate = r - value / slope;
      if (!(std::abs(evaluate(t, candidate)) < std::abs(value))) break;
      r = candidate;
    }
  }
  std::sort(result.begin(), result.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return result;
}

}  // namespace seaforce
