#include "seaforce/control/adaptive_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::kDt;

/// The plant the adaptive law assumes: (Jm/k) tau_s'' + b tau_s' + c tau_s = tau_m, integrated
/// with RK4 (8 sub-steps) under a zero-order-held command. The encoders read it back as
/// theta_m - theta_h = tau_s / k with the link at rest.
class SecondOrderTorquePlant {
 public:
  SecondOrderTorquePlant(double b, double c) : b_(b), c_(c) {}
  void step(double tau_m) {
    const double h = kDt / 8.0;
    for (int i = 0; i < 8; ++i) {
      auto f = [&](double x, double v) { return (tau_m - b_ * v - c_ * x) / jm_over_k_; };
      const double k1x = v_, k1v = f(x_, v_);
      const double k2x = v_ + 0.5 * h * k1v, k2v = f(x_ + 0.5 * h * k1x, v_ + 0.5 * h * k1v);
      const double k3x = v_ + 0.5 * h * k2v, k3v = f(x_ + 0.5 * h * k2x, v_ + 0.5 * h * k2v);
      const double k4x = v_ + h * k3v, k4v = f(x_ + h * k3x, v_ + h * k3v);
      x_ += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v_ += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
  }
  [[nodiscard]] ControllerInput measure(double t) const {
    const double omega = 2.0 * kPi * 4.0;
    return testing::input_with_spring_torque(x_, v_, 1.040, 0.2 * std::sin(omega * t),
                                             0.2 * omega * std::cos(omega * t),
                                             -0.2 * omega * omega * std::sin(omega * t));
  }

 private:
  double b_, c_;
  double jm_over_k_ = 0.00041 / 1.040;
  double x_ = 0.0, v_ = 0.0;
};

struct AdaptationRun {
  double b_hat, c_hat, rms_model_error, peak_estimate_change_last_second;
};

AdaptationRun run_adaptation(double b, double c, double seconds) {
  AdaptiveController ad(AdaptiveController::Parameters{}, kDt);
  SecondOrderTorquePlant plant(b, c);
  const int n = static_cast<int>(seconds / kDt);
  double sum_sq = 0.0;
  int count = 0;
  double c_min = 1e9, c_max = -1e9;
  for (int i = 0; i < n; ++i) {
    const ControllerInput in = plant.measure(i * kDt);
    const ControllerOutput out = ad.update(in);
    EXPECT_TRUE(std::isfinite(out.tau_m));
    if (i >= n - 3000) {
      const double e = 1.040 * in.theta_m - out.tau_r;
      sum_sq += e * e;
      ++count;
      c_min = std::min(c_min, ad.state().c_hat);
      c_max = std::max(c_max, ad.state().c_hat);
    }
    plant.step(out.tau_m);
  }
  return {ad.state().b_hat, ad.state().c_hat, std::sqrt(sum_sq / count), c_max - c_min};
}

TEST(AdaptiveController, EstimatesConvergeOnASyntheticSecondOrderPlant) {
  // b = 0.01 s, c = 2.64 (the wood load's 1 + Jm/J_W): both regressors matter at 4 Hz.
  const AdaptationRun r = run_adaptation(0.01, 2.64, 20.0);
  EXPECT_NEAR(r.b_hat, 0.01, 0.002);
  EXPECT_NEAR(r.c_hat, 2.64, 0.05);
  EXPECT_LT(r.peak_estimate_change_last_second, 0.01);  // settled
  EXPECT_LT(r.rms_model_error, 1e-3);                   // tau_s follows the reference model
}

TEST(AdaptiveController, EstimatesConvergeForAPureInertiaLoad) {
  const AdaptationRun r =
      run_adaptation(0.0, 1.0 + 0.00041 / 0.0039, 20.0);  // metal load: c = 1.105
  EXPECT_NEAR(r.b_hat, 0.0, 0.002);
  EXPECT_NEAR(r.c_hat, 1.105, 0.05);
  EXPECT_LT(r.rms_model_error, 1e-3);
}

TEST(AdaptiveController, ReferenceModelStartsOnTheMeasuredTorque) {
  AdaptiveController ad;
  const ControllerOutput out = ad.update(testing::input_with_spring_torque(0.4, 0.0, 1.040, 0.4));
  EXPECT_NEAR(out.tau_r, 0.4, 1e-12);
  EXPECT_NEAR(ad.state().s, 0.0, 1e-12);
  // s is a tracking measure, not a sliding variable: the w output stays undefined.
  EXPECT_TRUE(std::isnan(out.w));
}

TEST(AdaptiveController, ConfigureRejectsAnInitialEstimateBeyondTheLimit) {
  AdaptiveController ad;
  AdaptiveController::Parameters p;
  p.initial_c = 60.0;
  try {
    ad.configure(p, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller.initial_c = 60 is out of range: allowed [-50, 50]");
  }
}

// At k = 1e5 the law's command was 1e-6 Nm with status 0 and tau_s exactly 0 (the motor stuck
// in its friction, so (28) never adapted): configure() refuses such a spring, naming the fields.
TEST(AdaptiveController, RefusesASpringTooStiffForItsTrackingBandwidth) {
  AdaptiveController::Parameters p;
  p.nominal.spring_stiffness = 1.0e5;
  try {
    AdaptiveController ad(p, kDt);
    FAIL() << "configured";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    // sqrt(1e5 / 4.1e-4) / 2 pi = 2485.6 Hz; (Jm/k) (2 pi 16)^2 = 4.144e-5 Nm/Nm.
    for (const char* part : {"controller.tracking_bandwidth = 16 Hz", "2486 Hz", "4.144e-05",
                             "controller.nominal.spring_stiffness = 1e+05",
                             "controller.nominal.motor_inertia", "never adapt"}) {
      EXPECT_NE(what.find(part), std::string::npos) << part << " in " << what;
    }
  }
  // The threshold is 0.9 times the nominal motor-spring frequency sqrt(k/Jm) / 2 pi.
  p.nominal.spring_stiffness = 4.0;
  const double threshold =
      kMinTrackingBandwidthRatio * std::sqrt(4.0 / p.nominal.motor_inertia) / (2.0 * kPi);
  p.tracking_bandwidth = threshold * 1.001;
  EXPECT_NO_THROW(AdaptiveController(p, kDt));
  p.tracking_bandwidth = threshold * 0.999;
  EXPECT_THROW(AdaptiveController(p, kDt), ConfigError);
  // Table 1's spring: 8.02 Hz, so both the default 16 Hz and the 8 Hz tuning are accepted.
  EXPECT_FALSE(adaptive_law_scale_error(NominalModel{}, 16.0).has_value());
  EXPECT_FALSE(adaptive_law_scale_error(NominalModel{}, 8.0).has_value());
}

}  // namespace
}  // namespace seaforce
