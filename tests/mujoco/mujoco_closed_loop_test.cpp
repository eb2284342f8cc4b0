// Closed-loop cross-validation: the paper's 4 Hz, 0.2 Nm hold-and-release scenario (Figs. 4-9)
// run by simulate() on both engines. The controller sees only the sensor chain, which runs on
// each engine's state; the per-period RMS tracking errors (Table 4's statistic) must agree.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/mujoco/mujoco_plant_engine.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce {
namespace {

// Held from 0 to 1.4 s (release_time), free afterwards; the first period of each phase is a
// transient (the integral surface's start, the release).
constexpr TimeWindow kHeld{0.25, 1.25};
constexpr TimeWindow kReleased{1.5, 3.0};

struct Comparison {
  PeriodicErrorStatistics builtin;
  PeriodicErrorStatistics mujoco;
};

Comparison compare(ControllerKind kind, TimeWindow window) {
  Comparison out;
  for (PlantEngineKind engine : {PlantEngineKind::kBuiltin, PlantEngineKind::kMujoco}) {
    Scenario scenario;  // the hold-and-release defaults: configs/sine_hold_release.yaml
    scenario.controller.set_kind(kind);
    scenario.sim.engine = engine;
    const SimulationResult r = simulate(scenario);
    PeriodicErrorStatistics s =
        periodic_error_statistics(r.trace.column("t"), r.trace.column("tau_d"),
                                  r.trace.column("tau_s"), scenario.reference.frequency, window);
    (engine == PlantEngineKind::kBuiltin ? out.builtin : out.mujoco) = std::move(s);
  }
  return out;
}

// Every period's RMS error within `per_period` (relative) and the mean within `mean`.
void expect_agreement(ControllerKind kind, double per_period, double mean) {
  for (const TimeWindow& window : {kHeld, kReleased}) {
    const Comparison c = compare(kind, window);
    const std::string where =
        std::string(to_string(kind)) + (window.begin < 1.4 ? " held" : " released");
    ASSERT_EQ(c.builtin.periods, c.mujoco.periods) << where;
    ASSERT_GE(c.builtin.periods, 4u) << where;
    for (std::size_t p = 0; p < c.builtin.periods; ++p) {
      EXPECT_NEAR(c.mujoco.rms[p], c.builtin.rms[p], per_period * c.builtin.rms[p])
          << where << ", period " << p;
    }
    EXPECT_NEAR(c.mujoco.rms_mean, c.builtin.rms_mean, mean * c.builtin.rms_mean) << where;
  }
}

// The linear boundary-layer laws and the PID: the two engines agree to a fraction of a percent.
TEST(MujocoClosedLoop, IlaTrackingErrorMatchesBuiltinEngine) {
  expect_agreement(ControllerKind::kIla, 0.02, 0.01);
}

TEST(MujocoClosedLoop, IlarTrackingErrorMatchesBuiltinEngine) {
  expect_agreement(ControllerKind::kIlar, 0.02, 0.01);
}

TEST(MujocoClosedLoop, PassivePidTrackingErrorMatchesBuiltinEngine) {
  expect_agreement(ControllerKind::kPid, 0.02, 0.01);
}

// ISM switches at every period: its error (2 mNm, a few encoder quanta of k 0.018 deg =
// 0.33 mNm) is a chattering limit cycle that reacts to sub-step details, here how each engine
// treats dry friction and the hand's impedance within a sub-step.
TEST(MujocoClosedLoop, IsmTrackingErrorMatchesBuiltinEngine) {
  expect_agreement(ControllerKind::kIsm, 0.25, 0.10);
}

}  // namespace
}  // namespace seaforce
