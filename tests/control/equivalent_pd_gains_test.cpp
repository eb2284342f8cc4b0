// Each law reports the PD of Eq. (17) it closes the force loop with, from its configured
// (resolved) parameters: the numbers `seaforce analyze` builds its margins on.

#include "seaforce/control/equivalent_pd_gains.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "seaforce/control/adaptive_controller.hpp"
#include "seaforce/control/integral_sliding_mode_controller.hpp"
#include "seaforce/control/passive_pid_controller.hpp"
#include "seaforce/control/sliding_mode_controller.hpp"
#include "seaforce/control/super_twisting_controller.hpp"

namespace seaforce {
namespace {

constexpr double kDt = 1.0 / 3000.0;

TEST(EquivalentPdGains, SlidingModeHoldsTheSpringTorqueAndDampsWithItsSlope) {
  const SlidingModeController sm({}, kDt);
  const NominalModel& n = sm.parameters().nominal;
  const EquivalentPdGains g = sm.equivalent_pd_gains();
  ASSERT_TRUE(g.defined);
  EXPECT_EQ(g.k_p, -1.0);
  // lambda auto = 2 sqrt(k/Jm) (ERRATA 2): k_d = Jm/k lambda = 2 sqrt(Jm/k).
  EXPECT_NEAR(g.k_d, 2.0 * std::sqrt(n.motor_inertia / n.spring_stiffness), 1e-12);
  EXPECT_EQ(std::string(g.law), "equivalent control (14)");
}

TEST(EquivalentPdGains, IntegralSurfaceLawsReportTheirEquivalentControl) {
  IntegralSlidingModeController::Parameters p;
  p.lambda1 = 80.0;
  p.lambda2 = 1600.0;
  const IntegralSlidingModeController ism(p, kDt);
  const NominalModel& n = ism.parameters().nominal;
  const EquivalentPdGains g = ism.equivalent_pd_gains();
  ASSERT_TRUE(g.defined);
  // k_p = Jm/k lambda2 - 1, k_d = Jm/k lambda1.
  EXPECT_NEAR(g.k_p, n.motor_inertia / n.spring_stiffness * 1600.0 - 1.0, 1e-12);
  EXPECT_NEAR(g.k_d, n.motor_inertia / n.spring_stiffness * 80.0, 1e-12);
  const SuperTwistingController stw({}, kDt);
  EXPECT_EQ(stw.equivalent_pd_gains().k_p, stw.equivalent_control_gains().k_p);
  EXPECT_EQ(stw.equivalent_pd_gains().k_d, stw.equivalent_control_gains().k_d);
  EXPECT_EQ(stw.equivalent_pd_gains().k_p, 0.0) << "auto lambdas: no proportional action";
}

TEST(EquivalentPdGains, PassivePidReportsPAndDAndSaysWhetherItIsAPd) {
  PassivePidController::Parameters p;
  p.p_gain = 1.3;
  p.d_gain = 0.078;
  p.i_gain = 0.0;
  const EquivalentPdGains pd = PassivePidController(p, kDt).equivalent_pd_gains();
  EXPECT_TRUE(pd.defined);
  EXPECT_EQ(pd.k_p, 1.3);
  EXPECT_EQ(pd.k_d, 0.078);
  EXPECT_EQ(std::string(pd.law), "passive PD: P and D");
  p.i_gain = 4.0;
  EXPECT_NE(std::string(PassivePidController(p, kDt).equivalent_pd_gains().law).find("PID"),
            std::string::npos);
}

TEST(EquivalentPdGains, TheAdaptiveLawHasNoFixedPdAndSaysWhy) {
  const EquivalentPdGains g = AdaptiveController({}, kDt).equivalent_pd_gains();
  EXPECT_FALSE(g.defined);
  EXPECT_TRUE(std::isnan(g.k_p));
  EXPECT_NE(std::string(g.reason).find("estimates"), std::string::npos);
}

}  // namespace
}  // namespace seaforce
