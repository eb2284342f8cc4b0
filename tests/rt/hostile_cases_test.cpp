// Cases that MUST trip, beside the shipped scenarios that must not (ShippedScenario in
// oscillation_detector_test.cpp): the hostile runs of issue 21 that used to push a person with
// no fault. Each asserts the fault that stops it, its detection time and the torque before and
// after, as docs/realtime.md states them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "rt_rig.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/rt/safety_fault.hpp"

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;
using testing::RigOptions;

constexpr auto kActive = static_cast<std::uint8_t>(SupervisorState::kActive);
constexpr auto kFault = static_cast<std::uint8_t>(SupervisorState::kFault);

/// STW on a joint the hand holds throughout (`--controller stw --set human.schedule=held`).
Scenario held_stw() {
  Scenario s = testing::rig_scenario();
  s.controller.set_kind(ControllerKind::kStw);
  apply_override(s, "human.schedule=held");
  return s;
}

/// What a run did: when it went active and tripped, and its largest commands.
struct RunSummary {
  int active_at = -1;
  int fault_at = -1;
  double peak = 0.0;              ///< max |tau_command| over the whole run [Nm]
  double peak_after_fault = 0.0;  ///< from the tripping period on [Nm]
};

template <class R>
RunSummary run_and_summarise(R& rig, int periods) {
  RunSummary s;
  rig.supervisor().request_enable();
  for (int i = 0; i < periods; ++i) {
    const TraceRecord r = rig.step();
    if (r.state == kActive && s.active_at < 0) s.active_at = i;
    if (r.state == kFault && s.fault_at < 0) s.fault_at = i;
    s.peak = std::max(s.peak, std::abs(r.tau_command));
    if (s.fault_at >= 0) s.peak_after_fault = std::max(s.peak_after_fault, std::abs(r.tau_command));
  }
  return s;
}

// Item 1: the feedback is suddenly held back N datagrams (from sample 600, the supervisor active
// by then) on a held STW loop. Used to oscillate at 29 Hz with 1.76 Nm peaks (N = 20) and no
// fault. Now every late sample is zero torque and feedback_latency trips on the latency_limit +
// 1st one: N periods without a sample, then latency_limit + 1 late ones.
class DelayedFeedback : public ::testing::TestWithParam<std::tuple<int, Backend>> {};

TEST_P(DelayedFeedback, IsStoppedAtZeroTorqueWithinTheStatedTime) {
  const auto [delay, backend] = GetParam();
  constexpr int kDelayFrom = 600;
  RigOptions options;
  options.drive.faults.add(
      {SampleFaultKind::kFeedbackDelay, kDelayFrom, 100000, static_cast<double>(delay)});
  Rig<> rig(backend, held_stw(), options);
  const RunSummary s = run_and_summarise(rig, 3000);
  ASSERT_GE(s.active_at, 0);
  ASSERT_LT(s.active_at, kDelayFrom);
  ASSERT_GE(s.fault_at, 0) << "never tripped";
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kFeedbackLatency)
      << to_string(rig.supervisor().latched());
  const int latency_limit = rig.supervisor().config().latency_limit;
  EXPECT_LE(s.fault_at - kDelayFrom, delay + latency_limit + 1);
  EXPECT_EQ(s.peak_after_fault, 0.0) << "a late sample's velocity is not damped either";
  EXPECT_LE(s.peak, 1.0);
}

std::string delay_case(const ::testing::TestParamInfo<std::tuple<int, Backend>>& info) {
  return std::to_string(std::get<0>(info.param)) + "_datagrams_" +
         testing::backend_name(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(TenTwentyAndTwentyNine, DelayedFeedback,
                         ::testing::Combine(::testing::Values(10, 20, 29),
                                            ::testing::Values(Backend::kSim, Backend::kUdp)),
                         delay_case);

// Item 2: `--set human.schedule=held --set plant.spring_stiffness=5 --inject
// encoder_spike@3000+3000=1200`: a 1200-count offset of the motor encoder for 1 s. It used to be
// taken as motion on its third sample (377 rad/s implied) and controlled on for the whole second
// (a false 1.89 Nm of spring torque) with no fault, under either reaction.
class EncoderOffset : public ::testing::TestWithParam<SafeReaction> {};

TEST_P(EncoderOffset, TripsOnTheFourthRejectionAndIsNeverControlledOn) {
  Scenario scenario = testing::rig_scenario();
  apply_override(scenario, "human.schedule=held");
  apply_override(scenario, "plant.spring_stiffness=5");
  RigOptions options;
  options.drive.faults.add({SampleFaultKind::kEncoderSpike, 3000, 3000, 1200.0});
  options.supervisor = [reaction = GetParam()](SupervisorConfig& c) { c.reaction = reaction; };
  Rig<> rig(Backend::kSim, scenario, options);
  rig.supervisor().request_enable();
  rig.run(3000);
  ASSERT_EQ(rig.supervisor().state(), SupervisorState::kActive);
  int fault_at = -1;
  double peak_after = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const TraceRecord r = rig.step();
    if (r.state == kFault && fault_at < 0) fault_at = i;
    if (r.update_ns >= 0 && fault_at < 0) {
      ADD_FAILURE() << "the controller ran on sample " << i << " of the offset";
    }
    if (fault_at >= 0) peak_after = std::max(peak_after, std::abs(r.tau_command));
  }
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kEncoderSpike);
  EXPECT_EQ(fault_at, rig.supervisor().config().spike_limit) << "the 4th sample of the offset";
  // The reaction's own bound: damping on a genuine velocity, at most the cap; zero_torque 0.
  EXPECT_LE(peak_after, GetParam() == SafeReaction::kZeroTorque
                            ? 0.0
                            : rig.supervisor().config().reaction_torque_cap);
}

INSTANTIATE_TEST_SUITE_P(BothReactions, EncoderOffset,
                         ::testing::Values(SafeReaction::kDamping, SafeReaction::kZeroTorque),
                         [](const ::testing::TestParamInfo<SafeReaction>& info) {
                           return std::string(to_string(info.param));
                         });

// Item 3: `--controller stw --set controller.proportional_gain=1 --set human.schedule=held`
// chattered at 339 Hz with 2 Nm peaks for the whole run with no fault. Now limit_cycle trips.
TEST(HighFrequencyLimitCycle, StwWithAlphaOneOnAHeldJointTrips) {
  Scenario scenario = held_stw();
  apply_override(scenario, "controller.proportional_gain=1");
  Rig<> rig(Backend::kSim, scenario, {});
  const RunSummary s = run_and_summarise(rig, 9000);
  ASSERT_GE(s.active_at, 0);
  ASSERT_GE(s.fault_at, 0) << "never tripped";
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kLimitCycle)
      << to_string(rig.supervisor().latched());
  // docs/realtime.md: within 0.1 s of going active.
  EXPECT_LE(s.fault_at - s.active_at, 300);
}

}  // namespace
}  // namespace seaforce::rt
