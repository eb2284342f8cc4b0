#include "seaforce/analysis/polynomial.hpp"

#include <gtest/gtest.h>

#include <complex>
#include <vector>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using Complex = std::complex<double>;

TEST(Polynomial, EvaluatesInDescendingPowers) {
  const Polynomial p{{2.0, 0.0, -1.0, 5.0}};  // 2 s^3 - s + 5
  EXPECT_DOUBLE_EQ(evaluate(p, 2.0), 19.0);
  const Complex at_j = evaluate(p, Complex{0.0, 1.0});  // -2j - j + 5
  EXPECT_DOUBLE_EQ(at_j.real(), 5.0);
  EXPECT_DOUBLE_EQ(at_j.imag(), -3.0);
}

TEST(Polynomial, LeadingZerosAreIgnored) {
  const Polynomial p{{0.0, 0.0, 1.0, 3.0, 2.0}};
  EXPECT_EQ(p.degree(), 2u);
  EXPECT_DOUBLE_EQ(p.leading_coefficient(), 1.0);
  EXPECT_EQ(trim(p).coefficients, (std::vector<double>{1.0, 3.0, 2.0}));
  const auto r = roots(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].real(), -2.0, 1e-14);
  EXPECT_NEAR(r[1].real(), -1.0, 1e-14);
}

TEST(Polynomial, AddAlignsConstantTermsAndMultiplyConvolves) {
  const Polynomial sum = add(Polynomial{{1.0, 1.0}}, Polynomial{{1.0, 0.0, 0.0}});
  EXPECT_EQ(sum.coefficients, (std::vector<double>{1.0, 1.0, 1.0}));
  const Polynomial product = multiply(Polynomial{{1.0, 1.0}}, Polynomial{{1.0, -1.0}});
  EXPECT_EQ(product.coefficients, (std::vector<double>{1.0, 0.0, -1.0}));
  // Cancelling leading terms leave a lower degree.
  EXPECT_EQ(add(Polynomial{{1.0, 2.0}}, Polynomial{{-1.0, 0.0}}).coefficients,
            (std::vector<double>{2.0}));
  EXPECT_EQ(derivative(Polynomial{{2.0, 0.0, -1.0, 5.0}}).coefficients,
            (std::vector<double>{6.0, 0.0, -1.0}));
  EXPECT_EQ(scale(Polynomial{{1.0, -2.0}}, 3.0).coefficients, (std::vector<double>{3.0, -6.0}));
}

TEST(Polynomial, RootsOfAProductAreItsFactors) {
  const std::vector<Complex> expected{{-3.0, 0.0}, {-2.0, 0.0}, {-1.0, 0.0}, {4.0, 0.0}};
  const auto r = roots(from_roots(expected, 2.5));
  ASSERT_EQ(r.size(), expected.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r[i].real(), expected[i].real(), 1e-12);
    EXPECT_NEAR(r[i].imag(), 0.0, 1e-12);
  }
}

TEST(Polynomial, RootsOfALightlyDampedPairAreTheConjugates) {
  const double omega = 50.0;
  const double zeta = 0.2;
  const auto r = roots(Polynomial{{1.0, 2.0 * zeta * omega, omega * omega}});
  ASSERT_EQ(r.size(), 2u);
  const double damped = omega * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(r[0].real(), -zeta * omega, 1e-11);
  EXPECT_NEAR(r[0].imag(), -damped, 1e-11);
  EXPECT_NEAR(r[1].imag(), damped, 1e-11);
}

TEST(Polynomial, RootsSpanningSixDecadesKeepRelativeAccuracy) {
  const std::vector<Complex> expected{{-1.0e3, 0.0}, {-1.0, 0.0}, {-1.0e-3, 0.0}};
  const auto r = roots(from_roots(expected));
  ASSERT_EQ(r.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[i].real() / expected[i].real(), 1.0, 1e-9) << i;
  }
}

TEST(Polynomial, ConstantHasNoRootsAndZeroPolynomialIsRejected) {
  EXPECT_TRUE(roots(Polynomial{{3.0}}).empty());
  EXPECT_TRUE((Polynomial{{0.0, 0.0}}.is_zero()));
  EXPECT_THROW((void)roots(Polynomial{{0.0}}), ConfigError);
  EXPECT_THROW((void)roots(Polynomial{{1.0, std::nan("")}}), ConfigError);
}

}  // namespace
}  // namespace seaforce
