// The calibration on a problem with a known answer: targets computed by the model itself at
// known friction and acceleration cut-off are fitted back from the shipped values, and a target
// the search never saw is predicted with the fitted model.

#include "seaforce/calibration/calibrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/config/field_table.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce::testing {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(SEAFORCE_SOURCE_DIR) / "configs";

CalibrationTarget periodic_target(std::string id, std::string config, std::string kind,
                                  TargetMetric metric, TargetRole role) {
  CalibrationTarget t;
  t.id = std::move(id);
  t.config = std::move(config);
  t.overrides = {"controller.kind=" + kind};
  t.metric = metric;
  t.settle_time = 1.0;
  t.periods = 8;
  t.paper = 1.0;  // replaced by the model's value at the true parameters
  t.role = role;
  return t;
}

/// Friction and the acceleration filter on ILA held and free (Table 4's ILA cells), with ILAR
/// held as the prediction.
CalibrationSpec synthetic_spec() {
  CalibrationSpec spec;
  spec.configs_dir = kConfigs;
  spec.parameters = {{"plant.motor_friction", 0.01, 0.2},
                     {"sensors.acceleration_cutoff", 8.0, 60.0}};
  spec.parameters[1].log = true;
  using enum TargetMetric;
  using enum TargetRole;
  spec.targets = {periodic_target("held_rms", "sine_held.yaml", "ila", kRmsMean, kFit),
                  periodic_target("held_max", "sine_held.yaml", "ila", kMaxMean, kFit),
                  periodic_target("free_rms", "sine_free.yaml", "ila", kRmsMean, kFit),
                  periodic_target("free_max", "sine_free.yaml", "ila", kMaxMean, kFit),
                  periodic_target("ilar_held_rms", "sine_held.yaml", "ilar", kRmsMean, kPredict)};
  spec.budget = 40;
  return spec;
}

/// The spec with the targets' paper values replaced by the model's at `truth`.
CalibrationSpec made_at(const std::vector<double>& truth) {
  CalibrationSpec spec = synthetic_spec();
  const Calibrator model(spec);
  const TargetValues made = model.evaluate(truth, std::vector<bool>(spec.targets.size(), true));
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    EXPECT_TRUE(std::isfinite(made.values[t])) << spec.targets[t].id << made.failures[t];
    spec.targets[t].paper = made.values[t];
  }
  return spec;
}

TEST(Calibrator, RecoversFrictionAndFilterCutoffFromTargetsTheModelMade) {
  const std::vector<double> truth = {0.09, 11.0};
  const CalibrationSpec spec = made_at(truth);
  const CalibrationResult r = Calibrator(spec).run();
  ASSERT_TRUE(r.ok) << r.failure;
  // The search starts from the shipped configs' 0.05 Nm and 15 Hz.
  EXPECT_DOUBLE_EQ(r.start[0], 0.05);
  EXPECT_DOUBLE_EQ(r.start[1], 15.0);
  EXPECT_GT(r.cost_before, 0.1);
  ASSERT_EQ(r.fitted.size(), 2u);
  // Within 3 % of the truth: the RMS and max errors move by several percent per 10 % of either.
  EXPECT_NEAR(r.fitted[0], truth[0], 0.03 * truth[0]);
  EXPECT_NEAR(r.fitted[1], truth[1], 0.03 * truth[1]);
  EXPECT_LT(r.cost_after, 1e-3);
  // The prediction the search never saw comes out right with the recovered model (2 %).
  const TargetOutcome& predicted = r.targets[4];
  EXPECT_NEAR(predicted.after, spec.targets[4].paper, 0.02 * spec.targets[4].paper);
  EXPECT_GT(std::fabs(predicted.relative_error_before), 0.05);
  // No evaluation of the search measured the prediction.
  for (const CalibrationEvaluation& e : r.evaluations) EXPECT_TRUE(std::isnan(e.targets.values[4]));
  EXPECT_LE(r.evaluations.size(), spec.budget);
}

TEST(Calibrator, OneStartCanStopInTheOtherValleyOfTheFilter) {
  // The free RMS has its minimum near 24 Hz of cut-off: for a truth at 28 Hz, a local search
  // from 15 Hz settles near 19 Hz, where the free RMS matches and the free max does not. This
  // is why configs/calibration/paper.yaml draws a second start.
  const std::vector<double> truth = {0.09, 28.0};
  const CalibrationResult r = Calibrator(made_at(truth)).run();
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_LT(r.fitted[1], 21.0);
  EXPECT_GT(r.cost_after, 0.01);
}

TEST(Calibrator, StartsAfterTheFirstAreDrawnFromTheSeedAndShareTheBudget) {
  CalibrationSpec spec = made_at({0.09, 11.0});
  spec.starts = 2;
  spec.seed = 7;
  spec.budget = 13;  // 2 x (2n + 2) = 12, and one left over for the first start
  const CalibrationResult a = Calibrator(spec).run();
  const CalibrationResult b = Calibrator(spec).run();
  ASSERT_EQ(a.starts.size(), 2u);
  EXPECT_EQ(a.starts[0].from, a.start);
  EXPECT_NE(a.starts[1].from, a.start);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_GE(a.starts[1].from[j], spec.parameters[j].lower);
    EXPECT_LE(a.starts[1].from[j], spec.parameters[j].upper);
  }
  EXPECT_LE(a.starts[0].evaluations, 7u);
  EXPECT_LE(a.starts[1].evaluations, 6u);
  EXPECT_EQ(a.starts[1].from, b.starts[1].from);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) {
    EXPECT_EQ(a.evaluations[i].values, b.evaluations[i].values);
    EXPECT_EQ(a.evaluations[i].cost, b.evaluations[i].cost);
  }
  spec.seed = 8;
  EXPECT_NE(Calibrator(spec).run().starts[1].from, a.starts[1].from);
}

TEST(Calibrator, TheResultDoesNotDependOnTheThreadCount) {
  CalibrationSpec spec = synthetic_spec();
  spec.targets.resize(3);
  const std::vector<double> point = {0.07, 20.0};
  const std::vector<bool> all(3, true);
  spec.threads = 1;
  const TargetValues one = Calibrator(spec).evaluate(point, all);
  spec.threads = 3;
  const TargetValues three = Calibrator(spec).evaluate(point, all);
  EXPECT_EQ(one.values, three.values);
}

TEST(Calibrator, EvaluateRefusesValuesThatAreNotOnePerParameter) {
  const Calibrator calibrator(synthetic_spec());
  const std::vector<bool> all(5, true);
  EXPECT_THROW((void)calibrator.evaluate(std::vector<double>{0.05}, all), ConfigError);
  EXPECT_THROW((void)calibrator.evaluate(std::vector<double>{0.05, 15.0}, {true}), ConfigError);
}

TEST(Calibrator, CalibratedYamlMergedAfterAConfigGivesItTheFittedValues) {
  const CalibrationSpec spec = synthetic_spec();
  const std::string yaml = calibrated_yaml(spec, std::vector<double>{0.0712, 23.5}, "fitted\n");
  EXPECT_EQ(yaml.rfind("# fitted\n", 0), 0u) << yaml;
  ScenarioBuilder b;
  b.merge_file(kConfigs / "sine_held.yaml");
  b.merge_yaml(yaml, "calibrated.yaml");
  b.apply_override("controller.kind=ilar");
  const Scenario s = b.build();
  EXPECT_EQ(s.plant.motor_friction, 0.0712);
  EXPECT_EQ(s.sensors.acceleration_cutoff, 23.5);
  EXPECT_EQ(s.human.stiffness, 10.0);  // what calibrated.yaml does not name is the file's
}

}  // namespace
}  // namespace seaforce::testing
