// The disturbance-observer law: its observer against the closed form, the step time constant
// its design predicts on the nominal plant, Coulomb friction rejected where the same PD without
// the observer is not, and bounded output for wild inputs.

#include "seaforce/control/disturbance_observer_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "closed_loop_support.hpp"
#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using Parameters = DisturbanceObserverController::Parameters;
using testing::input_with_spring_torque;
using testing::kDt;

Parameters& dob(ControllerConfig& c) { return c.parameters<Parameters>(); }

// A standing offset between the spring torque and the command is a disturbance the observer
// integrates away: with P = D = 0 and the motor at rest, d-hat ramps by (1 - pole) times the
// offset each sample (the observer's integral action) until the command saturates; then it sees
// the clipped command and settles at tau_s - torque_limit instead of winding up.
TEST(DisturbanceObserver, StandingOffsetIsIntegratedWithoutWindUp) {
  Parameters p;
  p.p_gain = 0.0;
  p.d_gain = 0.0;
  DisturbanceObserverController c(p, kDt);
  const double pole = std::exp(-2.0 * kPi * p.observer_bandwidth * kDt);
  double expected = 0.0;
  double command = 0.0;  // nothing was commanded before the first sample
  for (int n = 0; n < 3000; ++n) {
    const ControllerOutput out = c.update(input_with_spring_torque(0.3, 0.0, 1.040, 0.5));
    expected = pole * expected + (1.0 - pole) * (0.3 - command);
    ASSERT_NEAR(c.state().disturbance, expected, 1e-12) << n;
    ASSERT_NEAR(out.tau_m, std::min(p.torque_limit, 0.5 - expected), 1e-12) << n;
    command = std::min(p.torque_limit, 0.5 - expected);
  }
  EXPECT_NEAR(c.state().disturbance, 0.3 - p.torque_limit, 1e-9);
}

// Nominal plant, link held rigidly (a 1e4 Nm/rad hand), no friction: d-hat stays near zero and the
// error obeys Jm/k e'' + D e' + (1 + P) e = 0. With P = 3, D = 0.1 s the roots are -49.7 and -204
// rad/s: 40 ms after the step the slow one dominates, and the error decays at its rate.
TEST(DisturbanceObserver, StepDecaysWithTheDesignsDominantTimeConstant) {
  const double amplitude = 0.5;
  Scenario s = testing::with_step(testing::ideal_scenario(), amplitude, 0.05, 0.3);
  s.human.stiffness = 1.0e4;
  s.controller.set_kind(ControllerKind::kDob);
  s.controller.nominal() = NominalModel::from(s.plant);
  const Parameters& p = dob(s.controller);
  const double a = s.controller.nominal().motor_time_constant_sq();
  const double root = std::sqrt(p.d_gain * p.d_gain - 4.0 * a * (1.0 + p.p_gain));
  const double slow = (-p.d_gain + root) / (2.0 * a);
  ASSERT_NEAR(slow, -49.7, 0.1);

  const SimulationResult r = simulate(s);
  const std::vector<double> e = testing::tracking_error(r.trace);
  const std::size_t start = testing::step_row(r.trace, amplitude);
  const std::size_t i1 = testing::row_at(r.trace, r.trace.column("t")[start] + 0.04);
  const std::size_t i2 = testing::row_at(r.trace, r.trace.column("t")[start] + 0.12);
  const double t1 = r.trace.column("t")[i1];
  const double t2 = r.trace.column("t")[i2];
  ASSERT_GT(std::abs(e[i2]), 1e-4);
  const double rate = std::log(std::abs(e[i2]) / std::abs(e[i1])) / (t2 - t1);
  EXPECT_NEAR(rate, slow, 0.05 * std::abs(slow));  // 5%: sampling and the observer's lag
  EXPECT_NEAR(e.back(), 0.0, 1e-3);
}

// Motor Coulomb friction 0.1 Nm on an otherwise ideal plant, link held rigidly, a 2 Hz sine of
// 0.5 Nm: while the motor moves the friction is a disturbance of constant sign, which the PD
// alone (observer_bandwidth = 0) leaves in the error and the observer removes.
TEST(DisturbanceObserver, RejectsCoulombFrictionTheSamePdLeaves) {
  auto rms_error = [](double observer_bandwidth) {
    Scenario s = testing::ideal_scenario();
    s.reference.kind = ReferenceKind::kSine;
    s.reference.amplitude = 0.5;
    s.reference.frequency = 2.0;
    s.sim.duration = 2.0;
    s.human.stiffness = 1.0e4;
    s.plant.motor_friction = 0.1;
    s.controller.set_kind(ControllerKind::kDob);
    s.controller.nominal() = NominalModel::from(s.plant);
    dob(s.controller).observer_bandwidth = observer_bandwidth;
    const SimulationResult r = simulate(s);
    const std::vector<double> e = testing::tracking_error(r.trace);
    double sum = 0.0;
    const std::size_t begin = testing::row_at(r.trace, 1.0);
    for (std::size_t i = begin; i < e.size(); ++i) sum += e[i] * e[i];
    return std::sqrt(sum / static_cast<double>(e.size() - begin));
  };
  const double with_observer = rms_error(20.0);
  const double pd_alone = rms_error(0.0);
  EXPECT_GT(pd_alone, 0.01);
  EXPECT_LT(with_observer, 0.5 * pd_alone);
}

TEST(DisturbanceObserver, WildInputsGiveABoundedCommandAndABoundedEstimate) {
  DisturbanceObserverController c;
  const double inf = std::numeric_limits<double>::infinity();
  for (const double x :
       {1e300, -1e300, 1e150, -1e12, inf, -inf, std::numeric_limits<double>::quiet_NaN()}) {
    for (int field = 0; field < 4; ++field) {
      ControllerInput in = input_with_spring_torque(0.1, 0.0, 1.040, 0.2);
      double* fields[] = {&in.tau_d, &in.tau_d_ddot, &in.theta_m, &in.omega_m};
      *fields[field] = x;
      const ControllerOutput out = c.update(in);
      ASSERT_TRUE(std::isfinite(out.tau_m)) << x << " " << field;
      ASSERT_LE(std::abs(out.tau_m), c.parameters().torque_limit);
      ASSERT_LE(std::abs(c.state().disturbance), c.parameters().torque_limit);
      ASSERT_TRUE(std::isfinite(c.state().momentum));
      ASSERT_TRUE(std::isfinite(c.state().command));
    }
  }
}

TEST(DisturbanceObserver, ConfigureNamesTheField) {
  Parameters p;
  p.observer_bandwidth = -1.0;
  try {
    DisturbanceObserverController c(p, kDt);
    FAIL() << "accepted a negative bandwidth";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("controller.observer_bandwidth"), std::string::npos)
        << error.what();
  }
}

TEST(DisturbanceObserver, ReportsItsPdGains) {
  const DisturbanceObserverController c;
  const EquivalentPdGains g = c.equivalent_pd_gains();
  EXPECT_DOUBLE_EQ(g.k_p, 3.0);
  EXPECT_DOUBLE_EQ(g.k_d, 0.1);
}

}  // namespace
}  // namespace seaforce
