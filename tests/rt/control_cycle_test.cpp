// The loop body on its own: no heap allocation per period with either backend, the controller
// only runs while active and is reset on activation, a newly published controller is taken at a
// period boundary, and the command always respects the supervisor.

#include <gtest/gtest.h>

#include <cmath>

#include "rt_rig.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;

// One controller concept: what the loop runs is a Controller (parameters, state, configure)
// that can also be handed over by value. reset() and update() alone are not enough.
struct UpdateOnly {
  void reset() noexcept {}
  ControllerOutput update(const ControllerInput&) noexcept { return {}; }
};
static_assert(RealtimeController<AnyController>);
static_assert(!Controller<UpdateOnly> && !RealtimeController<UpdateOnly>);

class ControlCycleOn : public ::testing::TestWithParam<Backend> {};

TEST_P(ControlCycleOn, APeriodNeverAllocates) {
  Rig<> rig(GetParam(), testing::rig_scenario(), {});
  rig.supervisor().request_enable();
  rig.run(10);  // first-use effects (socket buffers, lazy init) happen outside the count
  // Counts the drive simulator's side of udp too: neither end allocates per period.
  seaforce::testing::AllocationCounter allocations;
  for (int i = 0; i < 3000; ++i) (void)rig.step();
  EXPECT_EQ(allocations.allocations(), 0u);
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive);
}

TEST_P(ControlCycleOn, TheControllerRunsOnlyWhileActive) {
  Rig<> rig(GetParam(), testing::rig_scenario(), {});
  for (int i = 0; i < 100; ++i) {
    const TraceRecord r = rig.step();
    EXPECT_EQ(r.update_ns, -1);
    EXPECT_EQ(r.tau_command, 0.0);
  }
  rig.supervisor().request_enable();
  int first_active = -1;
  for (int i = 0; i < 200; ++i) {
    const TraceRecord r = rig.step();
    if (r.state == static_cast<std::uint8_t>(SupervisorState::kActive) && first_active < 0) {
      first_active = i;
    }
    EXPECT_EQ(r.update_ns >= 0, r.state == static_cast<std::uint8_t>(SupervisorState::kActive));
  }
  EXPECT_EQ(first_active, 29) << "clean_samples = 30";
  EXPECT_EQ(rig.cycle().counters().active_cycles, 200u - 29u);
}

TEST_P(ControlCycleOn, APublishedControllerIsTakenAtTheNextPeriod) {
  Rig<> rig(GetParam(), testing::rig_scenario(), {});
  rig.supervisor().request_enable();
  rig.run(100);
  ControllerConfig config = testing::rig_scenario().controller;
  config.set_kind(ControllerKind::kIlar);
  auto& slot = rig.controllers().back();
  slot.config = config;
  slot.controller = make_controller(config, testing::rig_scenario().sim.control_period());
  slot.version = 7;
  rig.controllers().publish();
  const TraceRecord r = rig.step();
  EXPECT_EQ(r.parameter_version, 7u);
  EXPECT_EQ(rig.controllers().front().controller.kind(), ControllerKind::kIlar);
  EXPECT_EQ(rig.cycle().counters().parameter_updates, 1u);
  // Bumpless: the re-initialised integral surface leaves no transient beyond normal tracking.
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) worst = std::max(worst, std::abs(rig.step().tau_command));
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive);
}

TEST_P(ControlCycleOn, TracksTheReferenceWhileActive) {
  Rig<> rig(GetParam(), testing::rig_scenario(), {});
  rig.supervisor().request_enable();
  rig.run(3000);
  const CycleCounters& c = rig.cycle().counters();
  ASSERT_GT(c.active_cycles, 2900u);
  const double rms = std::sqrt(c.sum_squared_error / static_cast<double>(c.active_cycles));
  // ILA on a 0.2 Nm, 4 Hz sine, through the whole sensor chain: tens of mNm at most.
  EXPECT_LT(rms, 0.05);
}

std::string name(const ::testing::TestParamInfo<Backend>& param) {
  return testing::backend_name(param.param);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, ControlCycleOn,
                         ::testing::Values(Backend::kSim, Backend::kUdp), name);

}  // namespace
}  // namespace seaforce::rt
