// Running a sweep: the rows of any block of runs, on any number of threads, equal those of the
// whole sweep bit for bit; the statistics of concatenated blocks are those of the whole.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sweep/sweep.hpp"
#include "sweep/sweep_test_support.hpp"

namespace seaforce::testing {
namespace {

void expect_same_row(const SweepRow& a, const SweepRow& b) {
  EXPECT_EQ(a.run, b.run);
  ASSERT_EQ(a.perturbed.size(), b.perturbed.size());
  for (std::size_t p = 0; p < a.perturbed.size(); ++p) {
    EXPECT_TRUE(same_bits(a.perturbed[p], b.perturbed[p])) << a.run;
  }
  ASSERT_EQ(a.summary.values.size(), b.summary.values.size());
  for (std::size_t m = 0; m < a.summary.values.size(); ++m) {
    EXPECT_TRUE(same_bits(a.summary.values[m], b.summary.values[m])) << a.run << " metric " << m;
  }
  EXPECT_EQ(a.summary.defined, b.summary.defined);
  EXPECT_EQ(a.summary.diverged, b.summary.diverged);
  EXPECT_EQ(a.summary.divergence_reason, b.summary.divergence_reason);
}

TEST(RunSweep, ShardsOnOneThreadEqualTheWholeOnTwo) {
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  std::atomic<std::size_t> reported{0};
  const std::vector<SweepRow> whole =
      run_sweep(plan, {0, plan.runs()}, 2, [&](const SweepRow&) { ++reported; });
  EXPECT_EQ(reported.load(), plan.runs());
  ASSERT_EQ(whole.size(), plan.runs());

  std::vector<SweepRow> joined;
  for (std::size_t k = 1; k <= 3; ++k) {
    for (SweepRow& r : run_sweep(plan, shard_runs(plan.runs(), {k, 3}), 1)) {
      joined.push_back(std::move(r));
    }
  }
  ASSERT_EQ(joined.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) expect_same_row(joined[i], whole[i]);

  const std::vector<GroupStatistics> a = sweep_statistics(plan.layout(), whole);
  const std::vector<GroupStatistics> b = sweep_statistics(plan.layout(), joined);
  ASSERT_EQ(a.size(), 4u);  // 2 controllers x 2 grid points
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t g = 0; g < a.size(); ++g) {
    EXPECT_EQ(a[g].runs, 3u);
    for (std::size_t m = 0; m < a[g].metrics.size(); ++m) {
      EXPECT_TRUE(same_bits(a[g].metrics[m].mean, b[g].metrics[m].mean));
      EXPECT_TRUE(same_bits(a[g].metrics[m].std, b[g].metrics[m].std));
    }
  }
}

TEST(RunSweep, ARowIsTheSummaryOfSimulatingItsScenario) {
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  const SweepRow row = run_sweep_run(plan, 5);
  const SimulationResult result = simulate(plan.scenario(5));
  const RunSummary expected = summarize_for_sweep(result.scenario, result.trace);
  for (std::size_t m = 0; m < expected.values.size(); ++m) {
    EXPECT_TRUE(same_bits(row.summary.values[m], expected.values[m])) << m;
  }
  const std::size_t rms = plan.layout().metric_index("whole_run.rms");
  EXPECT_TRUE(std::isfinite(row.summary.values[rms]));
  EXPECT_FALSE(row.summary.diverged);
}

TEST(RunSweep, StatisticsLeaveOutDivergedSamples) {
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  std::vector<SweepRow> rows = run_sweep(plan, {0, 3}, 2);
  rows[1].summary.diverged = true;
  const std::vector<GroupStatistics> g = sweep_statistics(plan.layout(), rows);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].diverged, 1u);
  EXPECT_EQ(g[0].diverged_samples, std::vector<std::size_t>{1});
  EXPECT_EQ(g[0].metrics[0].count, 2u);
  EXPECT_DOUBLE_EQ(g[0].metrics[0].mean,
                   (rows[0].summary.values[0] + rows[2].summary.values[0]) / 2.0);
}

TEST(RunSweep, ARangeOutsideThePlanIsRefused) {
  const SweepPlan plan(ScenarioBuilder{}, short_sweep_spec());
  EXPECT_THROW((void)run_sweep(plan, {0, 2}, 1), std::out_of_range);
}

}  // namespace
}  // namespace seaforce::testing
