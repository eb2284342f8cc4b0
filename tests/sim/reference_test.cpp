#include "seaforce/sim/reference.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

/// Central differences of tau_d and tau_d_dot against the analytic derivatives.
void expect_derivatives_match(const ReferenceGenerator& g, double t) {
  const double d = 1e-6;
  const ReferenceSample s = g.sample(t);
  const ReferenceSample before = g.sample(t - d);
  const ReferenceSample after = g.sample(t + d);
  const double numeric_dot = (after.tau_d - before.tau_d) / (2.0 * d);
  const double numeric_ddot = (after.tau_d_dot - before.tau_d_dot) / (2.0 * d);
  EXPECT_NEAR(s.tau_d_dot, numeric_dot, 1e-6 * (1.0 + std::fabs(s.tau_d_dot))) << "t " << t;
  EXPECT_NEAR(s.tau_d_ddot, numeric_ddot, 1e-5 * (1.0 + std::fabs(s.tau_d_ddot))) << "t " << t;
}

TEST(ReferenceGenerator, SineDerivativesMatchNumericDifferentiation) {
  ReferenceParameters p;
  p.kind = ReferenceKind::kSine;
  p.amplitude = 0.2;
  p.frequency = 4.0;
  p.offset = 0.05;
  p.start_time = 0.1;
  const ReferenceGenerator g(p, 3.0);
  EXPECT_EQ(g.sample(0.05).tau_d, 0.05);
  EXPECT_NEAR(g.sample(0.1 + 1.0 / 16.0).tau_d, 0.25, 1e-12);  // a quarter period
  for (double t = 0.2; t < 3.0; t += 0.137) expect_derivatives_match(g, t);
  // The 4 Hz, 0.2 Nm task: |tau_d''| peaks at A (2 pi f)^2 = 126 Nm/s^2.
  EXPECT_NEAR(g.sample(0.1 + 1.0 / 16.0).tau_d_ddot, -0.2 * std::pow(2.0 * kPi * 4.0, 2), 1e-9);
}

TEST(ReferenceGenerator, ChirpSweepsLinearlyAndItsDerivativesMatch) {
  ReferenceParameters p;
  p.kind = ReferenceKind::kChirp;
  p.amplitude = 0.1;
  p.frequency = 1.0;
  p.frequency_end = 21.0;
  p.start_time = 0.0;
  const ReferenceGenerator g(p, 2.0);
  for (double t = 0.05; t < 2.0; t += 0.0913) expect_derivatives_match(g, t);
  // Instantaneous frequency phi' / (2 pi) = tau_d' / (A cos phi) where cos phi is large.
  for (const double t : {0.5, 1.0, 1.5}) {
    const ReferenceSample s = g.sample(t);
    const double f = 1.0 + 10.0 * t;
    const double cos_phi = s.tau_d_dot / (0.1 * 2.0 * kPi * f);
    EXPECT_NEAR(s.tau_d * s.tau_d / 0.01 + cos_phi * cos_phi, 1.0, 1e-9);
  }
  // After the sweep the frequency holds at f_end and the phase is continuous.
  EXPECT_NEAR(g.sample(2.0 + 1e-9).tau_d, g.sample(2.0).tau_d, 1e-6);
  expect_derivatives_match(g, 2.3);
}

TEST(ReferenceGenerator, StepAndSquareAreFlatBetweenTheirJumps) {
  ReferenceParameters p;
  p.kind = ReferenceKind::kStep;
  p.amplitude = 0.5;
  p.offset = 0.1;
  p.start_time = 1.0;
  const ReferenceGenerator step(p, 3.0);
  EXPECT_EQ(step.sample(0.999).tau_d, 0.1);
  EXPECT_EQ(step.sample(1.0).tau_d, 0.6);
  EXPECT_EQ(step.sample(2.0).tau_d_dot, 0.0);
  EXPECT_EQ(step.sample(2.0).tau_d_ddot, 0.0);

  p.kind = ReferenceKind::kSquare;
  p.frequency = 2.0;
  p.offset = 0.0;
  const ReferenceGenerator square(p, 3.0);
  EXPECT_EQ(square.sample(0.5).tau_d, 0.0);
  EXPECT_EQ(square.sample(1.0).tau_d, 0.5);
  EXPECT_EQ(square.sample(1.2).tau_d, 0.5);
  EXPECT_EQ(square.sample(1.25).tau_d, -0.5);
  EXPECT_EQ(square.sample(1.5).tau_d, 0.5);
  EXPECT_EQ(square.sample(1.3).tau_d_dot, 0.0);
}

TEST(ReferenceGenerator, ZeroIsZero) {
  ReferenceParameters p;
  p.kind = ReferenceKind::kZero;
  p.offset = 1.0;
  const ReferenceGenerator g(p, 1.0);
  const ReferenceSample s = g.sample(0.3);
  EXPECT_EQ(s.tau_d, 0.0);
  EXPECT_EQ(s.tau_d_dot, 0.0);
  EXPECT_EQ(s.tau_d_ddot, 0.0);
}

TEST(ReferenceParameters, ValidationRejectsBadValuesNamingTheField) {
  ReferenceParameters p;
  EXPECT_FALSE(p.validate().has_value());
  p.frequency = 0.0;
  EXPECT_EQ(*p.validate(), "reference.frequency = 0 is out of range: allowed (0, 1000] Hz");
  p = {};
  p.kind = static_cast<ReferenceKind>(9);
  EXPECT_NE(p.validate()->find("reference.kind"), std::string::npos);
  p = {};
  p.kind = ReferenceKind::kChirp;
  p.start_time = 3.0;
  EXPECT_THROW(ReferenceGenerator(p, 3.0), ConfigError);
}

}  // namespace
}  // namespace seaforce
