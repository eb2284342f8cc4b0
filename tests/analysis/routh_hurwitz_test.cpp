#include "seaforce/analysis/routh_hurwitz.hpp"

#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <vector>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using Complex = std::complex<double>;

int right_half_plane_roots(const Polynomial& p) {
  int count = 0;
  for (const auto& r : roots(p)) count += r.real() > 0.0 ? 1 : 0;
  return count;
}

TEST(RouthHurwitz, ProductOfLeftHalfPlaneFactorsIsStable) {
  const RouthHurwitzResult r = routh_hurwitz(Polynomial{{1.0, 6.0, 11.0, 6.0}});
  EXPECT_TRUE(r.stable);
  EXPECT_TRUE(r.regular);
  EXPECT_EQ(r.sign_changes, 0);
  // s^3 + 6 s^2 + 11 s + 6: first column 1, 6, (66 - 6) / 6 = 10, 6.
  EXPECT_EQ(r.first_column, (std::vector<double>{1.0, 6.0, 10.0, 6.0}));
}

TEST(RouthHurwitz, SignChangesCountRightHalfPlaneRoots) {
  EXPECT_EQ(routh_hurwitz(from_roots(std::vector<Complex>{{1.0, 0.0}, {-2.0, 0.0}, {-3.0, 0.0}}))
                .sign_changes,
            1);
  // The classic s^3 + s^2 + 2 s + 8: column 1, 1, -6, 8, two roots at 0.5 +- 2.7j.
  const RouthHurwitzResult r = routh_hurwitz(Polynomial{{1.0, 1.0, 2.0, 8.0}});
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.sign_changes, 2);
  EXPECT_EQ(right_half_plane_roots(Polynomial{{1.0, 1.0, 2.0, 8.0}}), 2);
}

TEST(RouthHurwitz, AgreesWithRootsOnSeededRandomPolynomials) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> real_part(-5.0, 5.0);
  std::uniform_real_distribution<double> imag_part(0.0, 5.0);
  std::uniform_int_distribution<int> degree(1, 7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = degree(rng);
    std::vector<Complex> r;
    int rhp = 0;
    while (static_cast<int>(r.size()) < n) {
      double re = real_part(rng);
      if (std::abs(re) < 0.05) continue;  // keep roots off the axis, where rounding decides
      const bool pair = static_cast<int>(r.size()) + 2 <= n && imag_part(rng) > 2.5;
      if (pair) {
        const double im = imag_part(rng) + 0.1;
        r.emplace_back(re, im);
        r.emplace_back(re, -im);
        rhp += re > 0.0 ? 2 : 0;
      } else {
        r.emplace_back(re, 0.0);
        rhp += re > 0.0 ? 1 : 0;
      }
    }
    const Polynomial p = from_roots(r, trial % 2 == 0 ? 1.0 : -0.3);
    const RouthHurwitzResult result = routh_hurwitz(p);
    if (!result.regular) continue;  // an accidental zero pivot: counts need the epsilon method
    EXPECT_EQ(result.sign_changes, rhp) << "trial " << trial;
    EXPECT_EQ(result.stable, rhp == 0) << "trial " << trial;
  }
}

TEST(RouthHurwitz, RootsOnTheImaginaryAxisAreNotStable) {
  // (s + 1)(s^2 + 1): the s^1 row vanishes; the auxiliary polynomial s^2 + 1 takes over.
  const RouthHurwitzResult r = routh_hurwitz(Polynomial{{1.0, 1.0, 1.0, 1.0}});
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.regular);
  EXPECT_EQ(r.sign_changes, 0);
  // A root at the origin: zero constant term.
  EXPECT_FALSE(is_hurwitz(Polynomial{{1.0, 2.0, 0.0}}));
  // A missing power with all others positive is never Hurwitz.
  EXPECT_FALSE(is_hurwitz(Polynomial{{1.0, 0.0, 1.0, 1.0}}));
}

TEST(RouthHurwitz, ZeroPivotIsReplacedByEpsilonAndCountsRightHalfPlaneRoots) {
  // s^4 + s^3 + 2 s^2 + 2 s + 3: the s^2 pivot is 2 - 2 = 0.
  const Polynomial p{{1.0, 1.0, 2.0, 2.0, 3.0}};
  const RouthHurwitzResult r = routh_hurwitz(p);
  EXPECT_FALSE(r.regular);
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.sign_changes, right_half_plane_roots(p));
  EXPECT_EQ(r.sign_changes, 2);
}

TEST(RouthHurwitz, SignOfLeadingCoefficientDoesNotMatter) {
  EXPECT_TRUE(is_hurwitz(Polynomial{{-1.0, -3.0, -2.0}}));
  EXPECT_TRUE(is_hurwitz(Polynomial{{4.0}}));
  EXPECT_TRUE(is_hurwitz(Polynomial{{2.0, 1.0}}));
  EXPECT_FALSE(is_hurwitz(Polynomial{{2.0, -1.0}}));
  EXPECT_THROW((void)routh_hurwitz(Polynomial{{0.0}}), ConfigError);
}

}  // namespace
}  // namespace seaforce
