#include "seaforce/control/resonator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

constexpr double kDt = 1.0 / 3000.0;

double phase_difference_deg(std::complex<double> a, std::complex<double> b) {
  return std::abs(std::arg(a / b)) * 180.0 / kPi;
}

class ResonatorResponse : public ::testing::TestWithParam<double> {};

TEST_P(ResonatorResponse, DiscreteResponseMatchesEq22BelowATenthOfNyquist) {
  Resonator r;
  r.configure(4.0, GetParam(), kDt);
  // Up to 100 Hz (Nyquist / 15). At exactly Nyquist / 10 = 150 Hz the Tustin warp of the
  // -40 dB/decade skirt reaches 1.7% in magnitude, so the 1% bound is asserted up to 100 Hz.
  for (double f : {0.25, 1.0, 2.0, 3.0, 5.0, 8.0, 20.0, 50.0, 100.0}) {
    const double omega = 2.0 * kPi * f;
    const std::complex<double> discrete = r.frequency_response(omega);
    const std::complex<double> continuous = r.continuous_response(omega);
    EXPECT_NEAR(std::abs(discrete) / std::abs(continuous), 1.0, 0.01) << f << " Hz";
    EXPECT_LT(phase_difference_deg(discrete, continuous), 1.0) << f << " Hz";
  }
}

TEST_P(ResonatorResponse, PrewarpingMakesTheResponseExactAtTheTaskFrequency) {
  const double psi = GetParam();
  Resonator r;
  r.configure(4.0, psi, kDt);
  const std::complex<double> at_wr = r.frequency_response(2.0 * kPi * 4.0);
  // R(j wr) = 1 / (2 j psi): magnitude 1/(2 psi), phase -90 degrees.
  EXPECT_NEAR(std::abs(at_wr), 1.0 / (2.0 * psi), 1e-9 / psi);
  EXPECT_NEAR(std::arg(at_wr), -kPi / 2.0, 1e-9);
  EXPECT_NEAR(std::abs(at_wr - r.continuous_response(2.0 * kPi * 4.0)), 0.0, 1e-9 / psi);
}

TEST_P(ResonatorResponse, TimeDomainSineSettlesOnTheFrequencyResponse) {
  const double psi = GetParam();
  Resonator r;
  r.configure(4.0, psi, kDt);
  Resonator::State s;
  const double omega = 2.0 * kPi * 4.0;
  // Long enough for the transient e^{-psi wr t} to die: 40 / (psi wr) seconds.
  const int n = static_cast<int>(40.0 / (psi * omega) / kDt) + 3000;
  double peak = 0.0;
  for (int i = 0; i < n; ++i) {
    const double y = r.step(s, std::sin(omega * i * kDt));
    if (i > n - 3000) peak = std::max(peak, std::abs(y));
  }
  EXPECT_NEAR(peak, 1.0 / (2.0 * psi), 1e-3 / psi);
}

INSTANTIATE_TEST_SUITE_P(Damping, ResonatorResponse, ::testing::Values(0.05, 0.3, 0.9, 1.0));

TEST(Resonator, UnitDcGainAndNoOvershootWhenOverdamped) {
  Resonator r;
  r.configure(4.0, 1.0, kDt);
  Resonator::State s;
  double y = 0.0;
  double peak = 0.0;
  for (int i = 0; i < 6000; ++i) {
    y = r.step(s, 2.0);
    peak = std::max(peak, y);
  }
  EXPECT_NEAR(y, 2.0, 1e-9);
  EXPECT_LE(peak, 2.0 + 1e-9);
}

TEST(Resonator, RejectsAFrequencyAtOrAboveNyquist) {
  Resonator r;
  EXPECT_THROW(r.configure(1500.0, 0.9, kDt), ConfigError);
  try {
    r.configure(4.0, 0.0, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.resonator.damping = 0"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seaforce
