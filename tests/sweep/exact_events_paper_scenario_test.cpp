// sim.integrator = exact_events on the paper's tracking scenario (configs/sine_hold_release.yaml,
// ISM): the same physics as the default RK4 with impulse friction, within what the impulse
// approximation costs, and reachable from a sweep.

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sweep/run_summary.hpp"
#include "seaforce/sweep/sweep.hpp"

namespace seaforce {
namespace {

Scenario paper_scenario(const std::string& integrator) {
  const std::vector<std::string> overrides = {"controller.kind=ism",
                                              "sim.integrator=" + integrator};
  return load_scenario(SEAFORCE_SOURCE_DIR "/configs/sine_hold_release.yaml", overrides);
}

double rms(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

TEST(ExactEventsIntegrator, TracksThePaperScenarioAsRk4Does) {
  const SimulationResult rk4 = simulate(paper_scenario("rk4"));
  const SimulationResult events = simulate(paper_scenario("exact_events"));
  ASSERT_EQ(events.scenario.sim.integrator, PlantIntegrator::kExactEvents);
  const std::span<const double> tau_d = rk4.trace.column("tau_d");
  const std::span<const double> a = rk4.trace.column("tau_s");
  const std::span<const double> b = events.trace.column("tau_s");
  ASSERT_EQ(a.size(), b.size());
  // Both track the 0.2 Nm sine to ~0.02 Nm RMS; they differ from each other by less than a
  // third of that, and their tracking errors agree to 10 %.
  const double error_rk4 = rms(a, tau_d);
  const double error_events = rms(b, tau_d);
  EXPECT_LT(rms(a, b), error_rk4 / 3.0);
  EXPECT_NEAR(error_events, error_rk4, 0.1 * error_rk4);
  EXPECT_FALSE(events.trace.first_non_finite());
}

TEST(ExactEventsIntegrator, ASweepRunsIt) {
  ScenarioBuilder base;
  base.merge_file(SEAFORCE_SOURCE_DIR "/configs/sine_hold_release.yaml");
  SweepSpec spec;
  spec.controllers = {"ism"};
  spec.overrides = {"sim.integrator=exact_events", "sim.duration=0.5", "human.release_time=0.25"};
  const SweepPlan plan(base, spec);
  ASSERT_EQ(plan.scenario(0).sim.integrator, PlantIntegrator::kExactEvents);
  const SweepRow row = run_sweep_run(plan, 0);
  const SimulationResult direct = simulate(plan.scenario(0));
  const SweepRow from_trace{0, {}, summarize_for_sweep(direct.scenario, direct.trace)};
  ASSERT_EQ(row.summary.values.size(), from_trace.summary.values.size());
  for (std::size_t m = 0; m < row.summary.values.size(); ++m) {
    EXPECT_EQ(std::isnan(row.summary.values[m]), std::isnan(from_trace.summary.values[m]));
    if (!std::isnan(row.summary.values[m])) {
      EXPECT_EQ(row.summary.values[m], from_trace.summary.values[m]) << m;
    }
  }
}

}  // namespace
}  // namespace seaforce
