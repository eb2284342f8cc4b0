// The measures of Section 5's experiments: Fig. 10's surface reaching time against the ideal
// SM reaching phase of ERRATA 12, the band it uses, and Table 4's error of the adaptive
// controller taken against its reference model.

#include "seaforce/sim/experiment_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/sim/closed_loop.hpp"

namespace seaforce::testing {
namespace {

Scenario held_step(ControllerKind kind, double amplitude) {
  Scenario s;
  s.controller.set_kind(kind);
  s.human.schedule = HumanSchedule::kHeld;
  s.reference.kind = ReferenceKind::kStep;
  s.reference.amplitude = amplitude;
  s.reference.start_time = 0.05;
  s.plant.motor_friction = 0.05;
  s.sim.duration = 0.4;
  return s;
}

double reaching_time(const Scenario& s) {
  const SimulationResult r = simulate(s);
  return surface_reaching_time(r.trace, s.reference.start_time, surface_reaching_band(s));
}

TEST(ExperimentMeasures, SmReachingTimeIsTheIdealOneWithFrictionAndScalesWithTheStep) {
  for (const double amplitude : {0.5, 1.0}) {
    const Scenario s = held_step(ControllerKind::kSm, amplitude);
    const SurfaceGains gains = resolve_surface_gains(s.controller);
    const double g = *find_number(s.controller, "switching_gain");
    const double jm_over_k = s.plant.motor_inertia / s.plant.spring_stiffness;
    // ERRATA 12: lambda A Jm / ((g - f) k), friction opposing the motor during the reaching phase.
    const double expected = gains.lambda1 * amplitude * jm_over_k / (g - s.plant.motor_friction);
    EXPECT_NEAR(reaching_time(s), expected, 0.1 * expected) << "step " << amplitude << " Nm";
  }
}

TEST(ExperimentMeasures, IntegralSurfacesAreReachedAtOnce) {
  // Eq. (20): the integral is re-initialised on the step, so the state starts on the surface.
  for (const ControllerKind kind : {ControllerKind::kIsm, ControllerKind::kIla}) {
    const Scenario s = held_step(kind, 1.0);
    EXPECT_LE(reaching_time(s), 1.5 / s.sim.control_rate);
  }
}

TEST(ExperimentMeasures, BandIsAShareOfTheBoundaryLayerOrOfIlasForLawsWithout) {
  Scenario ila;
  ila.controller.set_kind(ControllerKind::kIla);
  *find_number(ila.controller, "boundary_layer") = 10.0;
  EXPECT_DOUBLE_EQ(surface_reaching_band(ila), kSurfaceBandFraction * 10.0);
  Scenario sm;
  sm.controller.set_kind(ControllerKind::kSm);
  ASSERT_EQ(find_number(sm.controller, "boundary_layer"), nullptr);
  Scenario preset;
  preset.controller.set_kind(ControllerKind::kIla);
  EXPECT_DOUBLE_EQ(surface_reaching_band(sm),
                   kSurfaceBandFraction * *find_number(preset.controller, "boundary_layer"));
}

TEST(ExperimentMeasures, NoReachingTimeWithoutASlidingVariable) {
  Scenario s = held_step(ControllerKind::kSm, 0.5);
  s.controller.set_kind(ControllerKind::kPid);
  const SimulationResult r = simulate(s);
  EXPECT_TRUE(std::isnan(surface_reaching_time(r.trace, 0.05, 1.0)));
}

TEST(ExperimentMeasures, AdaptiveErrorIsTakenAgainstItsReferenceModel) {
  Scenario s;
  s.controller.set_kind(ControllerKind::kAdaptive);
  s.human.schedule = HumanSchedule::kFree;
  s.sim.duration = 2.0;
  EXPECT_STREQ(error_reference_column(s), "tau_r");
  const SimulationResult r = simulate(s);
  const RunMetrics m = settled_run_metrics(r.scenario, r.trace, 1.0);
  ASSERT_EQ(m.periodic.periods, 4u);

  // The same statistics by hand: e = tau_s - tau_r over the four whole periods after 1 s.
  const auto t = r.trace.column("t");
  const auto tau_s = r.trace.column("tau_s");
  const auto tau_r = r.trace.column("tau_r");
  const auto tau_d = r.trace.column("tau_d");
  double sum_r = 0.0, sum_d = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 1.0 - 1e-9) continue;
    sum_r += (tau_s[i] - tau_r[i]) * (tau_s[i] - tau_r[i]);
    sum_d += (tau_s[i] - tau_d[i]) * (tau_s[i] - tau_d[i]);
    ++n;
  }
  const double rms_r = std::sqrt(sum_r / static_cast<double>(n));
  const double rms_d = std::sqrt(sum_d / static_cast<double>(n));
  EXPECT_NEAR(m.periodic.rms_mean, rms_r, 0.05 * rms_r);
  // The reference model's lag at 4 Hz is most of the error against tau_d.
  EXPECT_LT(m.periodic.rms_mean, 0.5 * rms_d);

  Scenario ila = s;
  ila.controller.set_kind(ControllerKind::kIla);
  EXPECT_STREQ(error_reference_column(ila), "tau_d");
}

}  // namespace
}  // namespace seaforce::testing
