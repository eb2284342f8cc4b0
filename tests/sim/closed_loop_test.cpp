#include "seaforce/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/control/any_controller.hpp"
#include "support/allocation_counter.hpp"
#include "test_controllers.hpp"

namespace seaforce {
namespace {

double rms_error(const Trace& trace, double from, double to) {
  const auto t = trace.column("t");
  const auto tau_d = trace.column("tau_d");
  const auto tau_s = trace.column("tau_s");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (t[i] < from || t[i] >= to) continue;
    sum += (tau_s[i] - tau_d[i]) * (tau_s[i] - tau_d[i]);
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(ClosedLoop, FillsTheTraceOnePeriodPerRowWithoutAllocating) {
  Scenario s;
  s.sim.duration = 0.2;
  s.human.schedule = HumanSchedule::kHeld;
  SimulatedSea sea(s);
  const ReferenceGenerator reference(s.reference, s.sim.duration);
  testing::TestPdController controller;
  Trace trace(s.sim);
  testing::AllocationCounter counter;
  run_closed_loop(sea, controller, reference, trace);
  EXPECT_EQ(counter.allocations(), 0u);
  ASSERT_EQ(trace.size(), 600u);
  EXPECT_EQ(controller.state().updates, 600u);
  EXPECT_NEAR(trace.column("t")[599], 599.0 / 3000.0, 1e-12);
  EXPECT_NEAR(sea.time(), 0.2, 1e-12);
  // The PD has no sliding variable nor reference model: those columns are NaN.
  EXPECT_TRUE(std::isnan(trace.column("w")[10]));
  EXPECT_TRUE(std::isnan(trace.column("tau_r")[10]));
}

TEST(ClosedLoop, DeliveredTorqueIsTheCommandOfOnePeriodBefore) {
  Scenario s;
  s.sim.duration = 0.1;
  s.human.schedule = HumanSchedule::kHeld;
  s.sensors.actuation_delay_samples = 1;
  SimulatedSea sea(s);
  const ReferenceGenerator reference(s.reference, s.sim.duration);
  testing::TestPdController controller;
  Trace trace(s.sim);
  run_closed_loop(sea, controller, reference, trace);
  const auto command = trace.column("tau_m");
  const auto delivered = trace.column("tau_m_delivered");
  EXPECT_EQ(delivered[0], 0.0);
  for (std::size_t i = 1; i < trace.size(); ++i) ASSERT_EQ(delivered[i], command[i - 1]) << i;
}

TEST(ClosedLoop, TraceColumnsAreConsistentWithEachOther) {
  Scenario s;
  s.sim.duration = 0.5;
  s.human.release_time = 0.25;
  const SimulationResult r = simulate(s);
  const double k = s.plant.spring_stiffness;
  const auto tau_s = r.trace.column("tau_s");
  const auto theta_m = r.trace.column("theta_m");
  const auto theta_h = r.trace.column("theta_h");
  const auto tau_s_meas = r.trace.column("tau_s_meas");
  const double count = 0.018 * kPi / 180.0;
  for (std::size_t i = 0; i < r.trace.size(); ++i) {
    ASSERT_NEAR(tau_s[i], k * (theta_m[i] - theta_h[i]), 1e-12);  // no spring damping
    ASSERT_NEAR(tau_s_meas[i], tau_s[i], k * count);
  }
}

// The default scenario is the paper's stress test: 4 Hz, 0.2 Nm on the wood frame, held until
// 1.4 s and then released. Integral sliding mode keeps the torque error small in both phases.
TEST(ClosedLoop, SimulateWithIntegralSlidingModeTracksThroughTheRelease) {
  // RMS bounds: ISM switches at 3 kHz and stays within a few mNm; ILA trades accuracy inside
  // its boundary layer for a smooth command (the paper reports 14-21 mNm; measured here 28 and
  // 20 mNm held and released).
  struct Case {
    ControllerKind kind;
    double bound;  // [Nm]
  };
  for (const Case c : {Case{ControllerKind::kIsm, 0.01}, Case{ControllerKind::kIla, 0.05}}) {
    const ControllerKind kind = c.kind;
    Scenario s;
    s.controller.set_kind(kind);
    const SimulationResult r = simulate(s);
    ASSERT_EQ(r.trace.size(), 9000u);
    const double held = rms_error(r.trace, 0.5, 1.4);
    const double released = rms_error(r.trace, 1.9, 3.0);
    EXPECT_LT(held, c.bound) << to_string(kind);
    EXPECT_LT(released, c.bound) << to_string(kind);
    // The human's torque really changes at the release (the test is about robustness).
    const auto tau_human = r.trace.column("tau_human");
    double held_peak = 0.0;
    double released_peak = 0.0;
    for (std::size_t i = 1500; i < 4200; ++i)
      held_peak = std::fmax(held_peak, std::fabs(tau_human[i]));
    for (std::size_t i = 5700; i < 9000; ++i) {
      released_peak = std::fmax(released_peak, std::fabs(tau_human[i]));
    }
    EXPECT_GT(held_peak, 5.0 * released_peak) << to_string(kind);
  }
}

TEST(ClosedLoop, AnyControllerLoopAllocatesNothing) {
  Scenario s;
  s.sim.duration = 0.1;
  s.human.release_time = 0.05;
  SimulatedSea sea(s);
  const ReferenceGenerator reference(s.reference, s.sim.duration);
  AnyController controller = make_controller(s.controller, s.sim.control_period());
  Trace trace(s.sim);
  testing::AllocationCounter counter;
  run_closed_loop(sea, controller, reference, trace);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(trace.size(), 300u);
}

}  // namespace
}  // namespace seaforce
