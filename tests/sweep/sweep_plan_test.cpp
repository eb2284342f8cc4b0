// The plan of a sweep: run order, what each run's scenario holds, draws that depend only on the
// seed, the sample and the field, and the spec errors found before anything runs.

#include "seaforce/sweep/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "sweep/sweep_test_support.hpp"

namespace seaforce::testing {
namespace {

TEST(SweepPlan, RunsAreOrderedControllerGridPointSample) {
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  const SweepLayout& layout = plan.layout();
  ASSERT_EQ(plan.runs(), 12u);
  EXPECT_EQ(layout.controllers, (std::vector<std::string>{"ila", "ilar"}));
  // Run 7 = controller 1, grid point 0, sample 1.
  const SweepRunIndex at = layout.locate(7);
  EXPECT_EQ(at.controller, 1u);
  EXPECT_EQ(at.grid_point, 0u);
  EXPECT_EQ(at.sample, 1u);
  const Scenario s = plan.scenario(7);
  EXPECT_EQ(get_field(s, "controller.kind"), "ilar");
  EXPECT_EQ(s.human.stiffness, 50.0);
  EXPECT_EQ(plan.scenario(10).human.stiffness, 500.0);
  EXPECT_EQ(layout.run_label(10), "ilar human.stiffness=500 sample 1");
}

TEST(SweepPlan, PerturbedPlantKeepsTheNominalModelOfItsPoint) {
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  const Scenario point = plan.point_scenario(0, 0);
  for (std::size_t run = 0; run < 3; ++run) {
    const Scenario s = plan.scenario(run);
    const std::vector<double> values = plan.perturbed_values(run);
    EXPECT_EQ(s.plant.spring_stiffness, values[0]);
    EXPECT_NE(s.plant.spring_stiffness, point.plant.spring_stiffness);
    EXPECT_LE(std::abs(values[0] / point.plant.spring_stiffness - 1.0), 0.1);
    EXPECT_LE(std::abs(values[1] / point.plant.motor_inertia - 1.0), 0.05);
    EXPECT_EQ(s.controller.nominal().spring_stiffness, point.controller.nominal().spring_stiffness);
  }
}

TEST(SweepPlan, ADrawDependsOnlyOnSeedSampleAndField) {
  SweepSpec one = monte_carlo_spec();
  one.controllers = {"ilar"};
  one.parameters.clear();
  one.perturbations = {"plant.motor_inertia=5%"};
  const SweepPlan whole(ScenarioBuilder{}, monte_carlo_spec());
  const SweepPlan alone(ScenarioBuilder{}, one);
  for (std::size_t sample = 0; sample < 3; ++sample) {
    // Every controller and grid point of `whole` gets sample k's motor inertia, and so does a
    // plan that lists another controller alone and perturbs that field alone.
    const double expected = alone.perturbed_values(sample)[0];
    for (std::size_t first : {0u, 3u, 6u, 9u}) {
      EXPECT_EQ(whole.perturbed_values(first + sample)[1], expected) << first + sample;
    }
  }
  SweepSpec reseeded = one;
  reseeded.seed = 8;
  EXPECT_NE(SweepPlan(ScenarioBuilder{}, reseeded).perturbed_values(0)[0],
            alone.perturbed_values(0)[0]);
}

TEST(SweepPlan, FingerprintNamesTheSweep) {
  const SweepPlan a(ScenarioBuilder{}, monte_carlo_spec());
  const SweepPlan b(ScenarioBuilder{}, monte_carlo_spec());
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  SweepSpec other_seed = monte_carlo_spec();
  other_seed.seed = 8;
  EXPECT_NE(SweepPlan(ScenarioBuilder{}, other_seed).fingerprint(), a.fingerprint());
  SweepSpec other_base = monte_carlo_spec();
  other_base.overrides.push_back("plant.link_inertia=0.002");
  EXPECT_NE(SweepPlan(ScenarioBuilder{}, other_base).fingerprint(), a.fingerprint());
}

TEST(SweepPlan, TheBaseControllerNamesTheRunsWhenNoneIsListed) {
  ScenarioBuilder base;
  base.apply_override("controller.kind=stw");
  const SweepPlan plan(base, short_sweep_spec());
  EXPECT_EQ(plan.layout().controllers, (std::vector<std::string>{"stw"}));
  EXPECT_EQ(plan.runs(), 1u);
  EXPECT_FALSE(plan.layout().is_monte_carlo());
}

void expect_config_error(const SweepSpec& spec, const std::string& part) {
  try {
    const SweepPlan plan(ScenarioBuilder{}, spec);
    ADD_FAILURE() << "no error; expected one containing: " << part;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, InconsistentSpecsAreRefusedNamingTheOption) {
  SweepSpec no_perturbation = monte_carlo_spec();
  no_perturbation.perturbations.clear();
  expect_config_error(no_perturbation, "needs at least one --perturb");
  SweepSpec no_samples = monte_carlo_spec();
  no_samples.monte_carlo = 0;
  expect_config_error(no_samples, "--perturb needs --monte-carlo");
  SweepSpec twice = monte_carlo_spec();
  twice.controllers = {"ila", "ila"};
  expect_config_error(twice, "ila is listed twice");
  SweepSpec swept_and_perturbed = monte_carlo_spec();
  swept_and_perturbed.parameters = {"plant.spring_stiffness=100:200:2"};
  expect_config_error(swept_and_perturbed, "is also swept by --param");
  SweepSpec kind_override = monte_carlo_spec();
  kind_override.overrides.push_back("controller.kind=stw");
  expect_config_error(kind_override, "would replace every controller");
}

TEST(SweepPlan, APerturbedFieldAtZeroIsAWarningNotAnError) {
  SweepSpec spec = monte_carlo_spec();
  spec.perturbations = {"human.release_duration=5%"};
  const SweepPlan plan(ScenarioBuilder{}, spec);
  ASSERT_EQ(plan.warnings().size(), 1u);
  EXPECT_NE(plan.warnings()[0].find("human.release_duration is 0"), std::string::npos);
  EXPECT_EQ(plan.perturbed_values(5)[0], 0.0);
}

}  // namespace
}  // namespace seaforce::testing
