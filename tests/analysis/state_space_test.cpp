#include "seaforce/analysis/state_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seaforce/analysis/dense_matrix.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(DenseMatrix, ExponentialOfARotationGeneratorIsARotation) {
  const double angle = 0.7;
  const DenseMatrix e = matrix_exponential(DenseMatrix{2, 2, {0.0, angle, -angle, 0.0}});
  EXPECT_NEAR(e(0, 0), std::cos(angle), 1e-14);
  EXPECT_NEAR(e(0, 1), std::sin(angle), 1e-14);
  EXPECT_NEAR(e(1, 0), -std::sin(angle), 1e-14);
  EXPECT_NEAR(e(1, 1), std::cos(angle), 1e-14);
}

TEST(DenseMatrix, EigenvaluesAndSpectralRadiusOfATriangularMatrix) {
  const DenseMatrix m{3, 3, {0.5, 2.0, 1.0, 0.0, -0.9, 3.0, 0.0, 0.0, 0.2}};
  const auto lambda = eigenvalues(m);
  ASSERT_EQ(lambda.size(), 3u);
  EXPECT_NEAR(lambda[0].real(), -0.9, 1e-14);
  EXPECT_NEAR(lambda[1].real(), 0.2, 1e-14);
  EXPECT_NEAR(lambda[2].real(), 0.5, 1e-14);
  EXPECT_NEAR(spectral_radius(m), 0.9, 1e-14);
  EXPECT_THROW((void)eigenvalues(DenseMatrix{2, 3, std::vector<double>(6, 0.0)}), ConfigError);
  EXPECT_THROW((void)eigenvalues(DenseMatrix{2, 2, {1.0}}), ConfigError);
}

TEST(StateSpace, ZeroOrderHoldOfADoubleIntegratorIsExact) {
  const double period = 0.01;
  StateSpace model{DenseMatrix{2, 2, {0.0, 1.0, 0.0, 0.0}}, {0.0, 1.0}, {1.0, 0.0}, 0.0};
  const DiscreteStateSpace d = discretize_zoh(model, period);
  EXPECT_NEAR(d.a(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(d.a(0, 1), period, 1e-15);
  EXPECT_NEAR(d.a(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(d.a(1, 1), 1.0, 1e-15);
  EXPECT_NEAR(d.b[0], 0.5 * period * period, 1e-16);
  EXPECT_NEAR(d.b[1], period, 1e-15);
  EXPECT_DOUBLE_EQ(d.sample_time, period);

  // A unit force from rest: position t^2 / 2 at every sample, no integration error.
  const std::vector<double> y = simulate(d, std::vector<double>(101, 1.0));
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * period;
    EXPECT_NEAR(y[k], 0.5 * t * t, 1e-13) << k;
  }
}

TEST(StateSpace, InconsistentDimensionsAndPeriodsAreRejected) {
  StateSpace model{DenseMatrix{2, 2, {0.0, 1.0, 0.0, 0.0}}, {0.0, 1.0}, {1.0}, 0.0};
  EXPECT_THROW((void)discretize_zoh(model, 0.01), ConfigError);
  model.c = {1.0, 0.0};
  EXPECT_THROW((void)discretize_zoh(model, 0.0), ConfigError);
  EXPECT_THROW((void)discretize_zoh(model, std::nan("")), ConfigError);
}

}  // namespace
}  // namespace seaforce
