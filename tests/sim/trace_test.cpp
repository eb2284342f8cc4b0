#include "seaforce/sim/trace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

TEST(Trace, IsSizedFromTheRunAndRecordsColumnsWithoutAllocating) {
  SimulationParameters sim;
  sim.duration = 0.01;
  sim.control_rate = 3000.0;
  Trace trace(sim);
  ASSERT_EQ(trace.capacity(), 30u);
  testing::AllocationCounter counter;
  for (int i = 0; i < 40; ++i) {
    TraceRow row;
    row.t = i;
    row.tau_s = 2.0 * i;
    row.tau_human = -i;
    row.status = static_cast<std::uint16_t>(i);
    EXPECT_EQ(trace.record(row), i < 30);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  ASSERT_EQ(trace.size(), 30u);
  EXPECT_EQ(trace.column("tau_s")[7], 14.0);
  EXPECT_EQ(trace.column("tau_human")[29], -29.0);
  EXPECT_EQ(trace.status()[5], 5);
  EXPECT_EQ(trace.row(3).tau_s, 6.0);
  EXPECT_EQ(trace.value(Trace::kDoubleColumns, 4), 4.0);
  trace.clear();
  EXPECT_TRUE(trace.empty());
}

TEST(Trace, NamesItsColumnsAndRejectsUnknownOnes) {
  const auto names = Trace::column_names();
  ASSERT_EQ(names.size(), Trace::kColumns);
  EXPECT_EQ(names.front(), "t");
  EXPECT_EQ(names[5], "tau_m_delivered");
  EXPECT_EQ(names.back(), "status");
  EXPECT_TRUE(Trace::is_double_column("omega_h"));
  EXPECT_FALSE(Trace::is_double_column("status"));
  const Trace trace(4);
  EXPECT_THROW((void)trace.column("status"), std::out_of_range);
  EXPECT_THROW((void)trace.column("torque"), std::out_of_range);
  EXPECT_EQ(trace.column("w").size(), 0u);
}

TEST(Trace, FindsTheFirstNonFiniteValueOutsideTheUndefinedColumns) {
  Trace trace(10);
  for (int i = 0; i < 10; ++i) {
    TraceRow row;
    row.t = i;
    row.w = kNaN;  // a controller without a sliding variable
    row.tau_human = i >= 7 ? kInf : 0.0;
    row.theta_h = i >= 4 ? kNaN : 0.0;
    trace.record(row);
  }
  // Unmarked, the NaN of w is a failure like any other, and the earliest row wins.
  auto bad = trace.first_non_finite();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(Trace::column_names()[bad->column], "w");
  EXPECT_EQ(bad->row, 0u);

  trace.mark_undefined(Trace::column_index("w"));
  EXPECT_FALSE(trace.is_defined(Trace::column_index("w")));
  EXPECT_TRUE(trace.is_defined(Trace::column_index("status")));
  bad = trace.first_non_finite();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(Trace::column_names()[bad->column], "theta_h");
  EXPECT_EQ(bad->row, 4u);
  EXPECT_TRUE(std::isnan(bad->value));
}

TEST(Trace, SimulateMarksTheColumnsAControllerDoesNotOutput) {
  Scenario scenario;
  scenario.sim.duration = 0.01;
  scenario.human.schedule = HumanSchedule::kHeld;
  for (const ControllerKind kind :
       {ControllerKind::kPd, ControllerKind::kIla, ControllerKind::kAdaptive}) {
    scenario.controller.set_kind(kind);
    const SimulationResult r = simulate(scenario);
    EXPECT_EQ(r.trace.is_defined(Trace::column_index("w")), kind == ControllerKind::kIla);
    EXPECT_EQ(r.trace.is_defined(Trace::column_index("tau_r")), kind == ControllerKind::kAdaptive);
    EXPECT_FALSE(r.trace.first_non_finite().has_value());
  }
}

}  // namespace
}  // namespace seaforce
