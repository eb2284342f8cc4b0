// Section 5.1: "if we set the gain k = 0, the SM algorithm is unstable, while the ISM algorithm is
// still stable". With g = 0 only the equivalent controls act. Eq. (14) is a PD with k_p = -1,
// which leaves a closed-loop pole at s = 0: on an exact plant SM drifts but does not diverge.
// A torque constant 5% above the nominal one (ERRATA 12) moves that pole to the right half plane
// (about +1.2 rad/s with a held hand); Eq. (19) with k_p = 0 keeps all poles in the left one.

#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop_support.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

using testing::peak;
using testing::row_at;
using testing::tracking_error;

struct Envelope {
  double first_second;  ///< max |e| over [0, 1) s [Nm]
  double last_second;   ///< max |e| over [3, 4) s [Nm]
};

Envelope run_zero_gain(ControllerKind kind, double plant_torque_constant) {
  Scenario s;  // the prototype's sensors and friction, hand held, 4 Hz 0.2 Nm sine
  s.human.schedule = HumanSchedule::kHeld;
  s.controller.set_kind(kind);
  *find_number(s.controller, "switching_gain") = 0.0;
  s.controller.nominal().torque_constant = 0.42;
  s.plant.torque_constant = plant_torque_constant;
  s.sim.duration = 4.0;
  const SimulationResult r = simulate(s);
  const std::vector<double> e = tracking_error(r.trace);
  return {peak(e, 0, row_at(r.trace, 1.0)), peak(e, row_at(r.trace, 3.0), e.size())};
}

TEST(ZeroSwitchingGain, SlidingModeDivergesWithATorqueConstantFivePercentHigh) {
  const Envelope sm = run_zero_gain(ControllerKind::kSm, 0.441);
  EXPECT_GT(sm.last_second, 3.0 * sm.first_second);
  EXPECT_GT(sm.last_second, 0.5);
  // The mismatch is the cause: with the exact torque constant SM does not grow.
  const Envelope exact = run_zero_gain(ControllerKind::kSm, 0.42);
  EXPECT_LT(exact.last_second, 1.2 * exact.first_second);
}

TEST(ZeroSwitchingGain, IntegralSlidingModeStaysStableWithTheSameMismatch) {
  const Envelope ism = run_zero_gain(ControllerKind::kIsm, 0.441);
  EXPECT_LT(ism.last_second, 1.1 * ism.first_second);
  EXPECT_LT(ism.last_second, 0.15);
}

}  // namespace
}  // namespace seaforce
