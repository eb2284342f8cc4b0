// A run is refused before it starts when its trace cannot fit in memory, with the estimate.

#include "seaforce/config/run_memory.hpp"

#include <gtest/gtest.h>

#include "seaforce/sim/trace.hpp"

namespace seaforce {
namespace {

Scenario longest_fastest_run() {
  Scenario s;
  s.sim.duration = 3600.0;     // the longest run validate() allows
  s.sim.control_rate = 1.0e5;  // at the highest rate
  return s;
}

TEST(RunMemory, TheTraceIsRowsTimesColumns) {
  EXPECT_EQ(trace_row_bytes(), Trace::kDoubleColumns * sizeof(double) + sizeof(std::uint16_t));
  const Scenario s = longest_fastest_run();
  EXPECT_EQ(trace_bytes(s), 360'000'000ull * trace_row_bytes());
  // The default run: 3 s at 3 kHz.
  EXPECT_EQ(trace_bytes(Scenario{}), 9000ull * trace_row_bytes());
}

TEST(RunMemory, ARunThatDoesNotFitIsRefusedWithTheNumbers) {
  const auto problem = memory_shortfall(longest_fastest_run(), 1, 8ull << 30, "the simulation");
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(*problem,
            "the simulation needs 38 GiB for its trace (sim.duration 3600 s x sim.control_rate "
            "1e+05 Hz = 360000000 control periods x 114 bytes), more than the 8 GiB of memory "
            "available: shorten sim.duration or lower sim.control_rate");
}

TEST(RunMemory, RunsAtOnceAddUp) {
  Scenario s;
  s.sim.duration = 100.0;  // 300000 rows, 32 MiB
  EXPECT_FALSE(memory_shortfall(s, 1, 40ull << 20, "the sweep"));
  const auto problem = memory_shortfall(s, 2, 40ull << 20, "the sweep");
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("the sweep needs 65 MiB for 2 traces at once, 32 MiB each"),
            std::string::npos)
      << *problem;
  EXPECT_NE(problem->find("or run fewer at once"), std::string::npos) << *problem;
}

TEST(RunMemory, TheMachineReportsItsAvailableMemory) {
  const auto available = available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 0u);
  EXPECT_NO_THROW(check_memory_for_runs(Scenario{}, 1, "the simulation"));
}

}  // namespace
}  // namespace seaforce
