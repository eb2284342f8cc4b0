#include "seaforce/control/surface_gains.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/numeric.hpp"
#include "support/law_parameters.hpp"

namespace seaforce {
namespace {

TEST(SurfaceGains, AppendixAChoiceIsCriticallyDampedAt8HzForTable1) {
  const NominalModel table1;
  const SurfaceGains g = surface_gains_without_proportional_action(table1);
  EXPECT_NEAR(g.lambda2, 1.040 / 0.00041, 1e-9);
  EXPECT_NEAR(g.lambda1, 2.0 * std::sqrt(1.040 / 0.00041), 1e-9);
  EXPECT_NEAR(g.lambda1, 100.73, 0.01);
  EXPECT_NEAR(g.natural_frequency() / (2.0 * kPi), 8.0, 0.02);  // ERRATA 2: 8.0 Hz
  EXPECT_NEAR(g.damping_ratio(), 1.0, 1e-12);
}

TEST(SurfaceGains, AppendixAChoiceHasExactlyZeroProportionalGain) {
  for (double k : {0.3, 1.04, 7.7}) {
    for (double jm : {1e-5, 0.00041, 0.013}) {
      NominalModel m;
      m.spring_stiffness = k;
      m.motor_inertia = jm;
      const EquivalentControlGains pd =
          equivalent_control_gains(surface_gains_without_proportional_action(m), m);
      EXPECT_EQ(pd.k_p, 0.0) << "k = " << k << ", Jm = " << jm;
      EXPECT_NEAR(pd.k_d, 2.0 * std::sqrt(jm / k), 1e-12);
    }
  }
}

TEST(SurfaceGains, EquivalentControlGainsFollowEq19) {
  const NominalModel m;
  const EquivalentControlGains pd = equivalent_control_gains({120.0, 5000.0}, m);
  EXPECT_NEAR(pd.k_p, 0.00041 / 1.040 * 5000.0 - 1.0, 1e-12);
  EXPECT_NEAR(pd.k_d, 0.00041 / 1.040 * 120.0, 1e-12);
  // lambda2 below k/Jm inverts the feedback (k_p < 0), as Section 4.2 warns.
  EXPECT_LT(equivalent_control_gains({100.0, 1000.0}, m).k_p, 0.0);
}

TEST(SurfaceGains, FromBandwidthAndDampingRatio) {
  const SurfaceGains g = surface_gains_from_bandwidth(5.0, 0.7);
  const double omega = 2.0 * kPi * 5.0;
  EXPECT_NEAR(g.lambda1, 2.0 * 0.7 * omega, 1e-12);
  EXPECT_NEAR(g.lambda2, omega * omega, 1e-9);
  EXPECT_NEAR(g.damping_ratio(), 0.7, 1e-12);
}

TEST(SurfaceGains, ResolveReplacesOnlyTheMissingGains) {
  ControllerConfig config;
  testing::IsmParameters& c = testing::ism(config);
  const SurfaceGains automatic = resolve_surface_gains(config);
  EXPECT_NEAR(automatic.lambda2, 1.040 / 0.00041, 1e-9);
  EXPECT_NEAR(automatic.lambda1, 2.0 * std::sqrt(automatic.lambda2), 1e-9);

  c.lambda2 = 900.0;  // lambda1 follows for critical damping
  EXPECT_NEAR(resolve_surface_gains(config).lambda1, 60.0, 1e-12);
  c.lambda1 = 45.0;
  EXPECT_EQ(resolve_surface_gains(config).lambda1, 45.0);
  EXPECT_EQ(resolve_surface_gains(config).lambda2, 900.0);

  c.lambda2 = kNaN;  // lambda2 keeps k_p = 0
  EXPECT_NEAR(resolve_surface_gains(config).lambda2, 1.040 / 0.00041, 1e-9);
  EXPECT_EQ(resolve_surface_gains(config).lambda1, 45.0);
}

}  // namespace
}  // namespace seaforce
