#pragma once
/// Real polynomials in the Laplace variable s, the building block of TransferFunction.
///
/// Coefficients are stored in *descending* powers, the order in which transfer functions are
/// written (and numpy.polyval's):
///
///   Polynomial p{{1.0, 3.0, 2.0}};   // s^2 + 3 s + 2
///   roots(p);                        // {-2, -1}
///   evaluate(p, {0.0, 1.0});         // p(j)

#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace seaforce {

struct Polynomial {
  /// c[0] s^n + c[1] s^(n-1) + ... + c[n]. Leading zeros are allowed and ignored.
  std::vector<double> coefficients;

  /// The degree after leading zeros are dropped; 0 for a constant or the zero polynomial.
  [[nodiscard]] std::size_t degree() const noexcept;
  /// True when every coefficient is zero (or there are none).
  [[nodiscard]] bool is_zero() const noexcept;
  /// The first non-zero coefficient; 0 for the zero polynomial.
  [[nodiscard]] double leading_coefficient() const noexcept;
};

/// The same polynomial without leading zeros; the zero polynomial becomes {0}.
[[nodiscard]] Polynomial trim(const Polynomial& p);

/// p(s) by Horner's rule.
[[nodiscard]] std::complex<double> evaluate(const Polynomial& p, std::complex<double> s);
[[nodiscard]] double evaluate(const Polynomial& p, double s);

[[nodiscard]] Polynomial add(const Polynomial& a, const Polynomial& b);
[[nodiscard]] Polynomial multiply(const Polynomial& a, const Polynomial& b);
[[nodiscard]] Polynomial scale(const Polynomial& p, double factor);
[[nodiscard]] Polynomial derivative(const Polynomial& p);

/// leading * prod (s - r_i). Complex roots must come in conjugate pairs: the imaginary parts of
/// the product, which then vanish up to rounding, are dropped.
[[nodiscard]] Polynomial from_roots(std::span<const std::complex<double>> roots,
                                    double leading = 1.0);

/// All roots, as the eigenvalues of the (balanced) companion matrix of the monic polynomial,
/// sorted by real part, then imaginary part. Empty for a constant; throws ConfigError for the
/// zero polynomial or non-finite coefficients.
[[nodiscard]] std::vector<std::complex<double>> roots(const Polynomial& p);

}  // namespace seaforce
