// Every SafetyFault is tripped through both hardware backends (the in-process plant and the UDP
// drive protocol against a DriveSimulator), with a real controller in the loop, under both safe
// reactions, and each trip latches, names the right first fault and keeps the reaction's stated
// worst case (docs/realtime.md): zero torque, stage off (zero_torque); |tau| <= cap on a fresh
// velocity only, zero on a held one, for at most reaction_damping_time (damping). Before the trip
// no command is computed from a measurement that is not fresh. A long outage and a drive killed
// mid-run never push the link.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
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

constexpr int kFaultAt = 200;      // sample index of the injected fault (supervisor active by then)
constexpr int kMaxPeriods = 1200;  // every case trips well before this
constexpr double kDampingTime = 0.05;  // [s]: 150 periods, so that the tests see it end

/// A controller whose output turns NaN from a given update on: real controllers never do that
/// (they finalise their output), but the supervisor wraps *any* controller.
class NanAfter {
 public:
  using Parameters = AnyController::Parameters;
  using State = AnyController::State;

  NanAfter(AnyController inner, int after) : inner_(std::move(inner)), after_(after) {}
  void configure(const Parameters& parameters, double dt) { inner_.configure(parameters, dt); }
  void reset() noexcept { inner_.reset(); }
  [[nodiscard]] State state() const noexcept { return inner_.state(); }
  [[nodiscard]] const Parameters& parameters() const noexcept { return inner_.parameters(); }
  ControllerOutput update(const ControllerInput& in) noexcept {
    ControllerOutput out = inner_.update(in);
    if (++updates_ > after_) out.tau_m = kNaN;
    return out;
  }

 private:
  AnyController inner_;
  int after_;
  int updates_ = 0;
};

struct FaultCase {
  SafetyFault fault;
  std::function<void(RigOptions&)> setup;
  /// Timing injected at each period (the watchdog case); default on time.
  std::function<CycleTiming(int)> timing;
  /// Edits the scenario (the unstable-loop case).
  std::function<void(Scenario&)> scenario = nullptr;
  /// Stated detection delay (docs/realtime.md): periods from the injection to the trip; -1 when
  /// the trip depends on the case's own limits.
  int max_delay = -1;
};

/// The same case with its stated detection delay.
FaultCase within(FaultCase c, int periods) {
  c.max_delay = periods;
  return c;
}

FaultCase sample_fault(SafetyFault fault, SampleFaultKind kind, std::uint64_t length,
                       double magnitude) {
  return {fault,
          [=](RigOptions& o) {
            o.drive.faults.add({kind, kFaultAt, length, magnitude});
          },
          nullptr};
}

FaultCase supervisor_fault(SafetyFault fault, std::function<void(SupervisorConfig&)> edit) {
  return {fault, [=](RigOptions& o) { o.supervisor = edit; }, nullptr};
}

FaultCase case_for(SafetyFault fault) {
  switch (fault) {
    case SafetyFault::kSampleMissing:
      return within(sample_fault(fault, SampleFaultKind::kDrop, 40, 0.0), 30);
    case SafetyFault::kSampleRepeated:
      return within(sample_fault(fault, SampleFaultKind::kRepeat, 20, 0.0), 3);
    case SafetyFault::kSampleStale:
      return within(sample_fault(fault, SampleFaultKind::kFreezeTimestamp, 20, 0.0), 3);
    case SafetyFault::kSequenceJump:
      return within(sample_fault(fault, SampleFaultKind::kSequenceJump, 1, 1000.0), 0);
    case SafetyFault::kEncoderSpike:
      return within(sample_fault(fault, SampleFaultKind::kEncoderSpike, 20, 100000.0), 3);
    case SafetyFault::kInputNotFinite:
      return within(sample_fault(fault, SampleFaultKind::kNotFinite, 1, 0.0), 0);
    case SafetyFault::kMotorVelocity:
      return within(sample_fault(fault, SampleFaultKind::kMotorVelocity, 1, 500.0), 0);
    case SafetyFault::kLinkVelocity:
      return within(sample_fault(fault, SampleFaultKind::kLinkVelocity, 1, -500.0), 0);
    case SafetyFault::kSpringDeflection:
      // 50 counts per sample stays under the spike bound; it passes 2.9 rad after ~185 samples.
      return sample_fault(fault, SampleFaultKind::kEncoderDrift, 400, 50.0);
    case SafetyFault::kDriveFault:
      return within(sample_fault(fault, SampleFaultKind::kDriveFault, 1, 0.0), 0);
    case SafetyFault::kDeadlineMissed:
      return {fault, nullptr,
              [](int i) {
                CycleTiming t;
                if (i == kFaultAt) t.lateness_ns = 20'000'000;  // a 20 ms stall
                return t;
              },
              nullptr, 0};
    case SafetyFault::kControllerAnomaly:
      // |w| of ILA tracking a 4 Hz sine is well above 1e-3 Nm/s.
      return supervisor_fault(fault, [](SupervisorConfig& c) {
        c.max_sliding_variable = 1e-3;
        c.anomaly_limit = 5;
      });
    case SafetyFault::kTorqueSaturation:
      return supervisor_fault(fault, [](SupervisorConfig& c) {
        c.torque_limit = 0.01;
        c.reaction_torque_cap = 0.01;
        c.saturation_limit = 10;
      });
    case SafetyFault::kSlewSaturation:
      return supervisor_fault(fault, [](SupervisorConfig& c) {
        c.slew_limit = 0.1;
        c.slew_saturation_limit = 10;
      });
    case SafetyFault::kOutputNotFinite:
      return {fault, nullptr, nullptr};  // NanAfter controller, below
    case SafetyFault::kOscillation:
      // A PID with a P gain 100 times too high bangs between the limits.
      return {fault, nullptr, nullptr, [](Scenario& s) {
                s.controller.set_kind(ControllerKind::kPid);
                s.controller.parameters<PassivePidController::Parameters>().p_gain = 1000.0;
              }};
    case SafetyFault::kFeedbackLatency: {
      // The feedback suddenly 5 datagrams late: 5 periods without a sample (within
      // missing_limit), then samples answering a command 5 periods old.
      return within(sample_fault(fault, SampleFaultKind::kFeedbackDelay, 1000, 5.0), 5 + 3 + 1);
    }
    case SafetyFault::kLimitCycle:
      // STW with alpha = 1 on a held joint chatters at 339 Hz (issue 21).
      return {fault, nullptr, nullptr, [](Scenario& s) {
                s.controller.set_kind(ControllerKind::kStw);
                apply_override(s, "human.schedule=held");
                apply_override(s, "controller.proportional_gain=1");
              }};
  }
  return {fault, nullptr, nullptr};
}

class FaultThroughBackend
    : public ::testing::TestWithParam<std::tuple<SafetyFault, Backend, SafeReaction>> {};

/// The reaction's stated worst case, checked on one period in fault.
void expect_reaction_bounds(const TraceRecord& r, const SafetySupervisor& supervisor,
                            bool stage_enabled) {
  const SupervisorConfig& cfg = supervisor.config();
  ASSERT_TRUE(std::isfinite(r.tau_command));
  const auto damping_periods =
      static_cast<std::uint64_t>(std::llround(cfg.reaction_damping_time * 3000.0));
  if (cfg.reaction == SafeReaction::kZeroTorque ||
      supervisor.periods_in_fault() >= damping_periods) {
    EXPECT_EQ(r.tau_command, 0.0);
    EXPECT_FALSE(stage_enabled) << "safe torque off";
  } else if (r.fresh == 0) {
    EXPECT_EQ(r.tau_command, 0.0) << "damping on a held velocity";
  } else {
    EXPECT_LE(std::abs(r.tau_command), cfg.reaction_torque_cap);
    EXPECT_EQ(r.tau_command,
              clamp_symmetric(-cfg.reaction_damping * r.omega_m, cfg.reaction_torque_cap));
  }
}

TEST_P(FaultThroughBackend, TripsLatchesAndReacts) {
  const auto [fault, backend, reaction] = GetParam();
  const FaultCase c = case_for(fault);
  RigOptions options;
  if (c.setup) c.setup(options);
  auto edit = options.supervisor;
  options.supervisor = [edit, reaction = reaction](SupervisorConfig& s) {
    s.reaction = reaction;
    s.reaction_damping_time = kDampingTime;
    if (edit) edit(s);
  };
  Scenario scenario = testing::rig_scenario();
  if (c.scenario) c.scenario(scenario);

  auto run_case = [&](auto& rig) {
    rig.supervisor().request_enable();
    bool was_active = false;
    TraceRecord last;
    const int periods = rig.run_until(
        [&](const TraceRecord& r) {
          last = r;
          if (r.state == static_cast<std::uint8_t>(SupervisorState::kActive)) {
            was_active = true;
            // Before the trip: a period without a fresh sample commands nothing.
            if (r.fresh == 0) {
              EXPECT_EQ(r.tau_command, 0.0) << "cycle " << r.cycle;
            }
          }
          return r.state == static_cast<std::uint8_t>(SupervisorState::kFault);
        },
        kMaxPeriods, c.timing);
    EXPECT_LT(periods, kMaxPeriods) << "no trip";
    if (c.max_delay >= 0) {
      EXPECT_LE(static_cast<int>(last.cycle) - kFaultAt, c.max_delay) << "detected late";
    }
    EXPECT_TRUE(was_active) << "the supervisor must have been active before the fault";
    EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault);
    EXPECT_TRUE(rig.supervisor().latched().has(fault)) << to_string(rig.supervisor().latched());
    ASSERT_TRUE(rig.supervisor().first_fault().has_value());
    EXPECT_EQ(*rig.supervisor().first_fault(), fault)
        << "first " << to_string(*rig.supervisor().first_fault());
    EXPECT_GE(rig.supervisor().counters().condition_cycles[static_cast<std::size_t>(fault)], 1u);

    // The reaction, from the tripping period until well after the damping time, the fault's own
    // samples (held, dropped, not finite) included.
    const bool enabled_at_trip = rig.hardware().enabled();
    if (reaction == SafeReaction::kDamping && last.fresh == 1) {
      EXPECT_TRUE(enabled_at_trip);
    }
    expect_reaction_bounds(last, rig.supervisor(), enabled_at_trip);
    int torque_periods = last.tau_command != 0.0 ? 1 : 0;
    for (int i = 0; i < 250; ++i) {
      last = rig.step(c.timing ? c.timing(periods + i) : CycleTiming{});
      expect_reaction_bounds(last, rig.supervisor(), rig.hardware().enabled());
      if (last.tau_command != 0.0) ++torque_periods;
    }
    EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault) << "faults latch";
    EXPECT_LE(torque_periods, static_cast<int>(std::llround(kDampingTime * 3000.0)));
    if (reaction == SafeReaction::kZeroTorque) {
      EXPECT_EQ(torque_periods, 0);
    }
  };

  if (fault == SafetyFault::kOutputNotFinite) {
    const double dt = scenario.sim.control_period();
    Rig<NanAfter> rig(backend, scenario, options, [dt](const ControllerConfig& cfg) {
      return NanAfter(make_controller(cfg, dt), 100);
    });
    run_case(rig);
  } else {
    Rig<> rig(backend, scenario, options);
    run_case(rig);
  }
}

std::string case_name(
    const ::testing::TestParamInfo<std::tuple<SafetyFault, Backend, SafeReaction>>& info) {
  return std::string(to_string(std::get<0>(info.param))) + "_" +
         testing::backend_name(std::get<1>(info.param)) + "_" +
         std::string(to_string(std::get<2>(info.param)));
}

INSTANTIATE_TEST_SUITE_P(EveryFault, FaultThroughBackend,
                         ::testing::Combine(::testing::ValuesIn(kAllSafetyFaults),
                                            ::testing::Values(Backend::kSim, Backend::kUdp),
                                            ::testing::Values(SafeReaction::kDamping,
                                                              SafeReaction::kZeroTorque)),
                         case_name);

/// The true state of the sim backend's plant.
SeaState true_state(Rig<>& rig) {
  return static_cast<const SimActuator&>(rig.hardware()).drive().sea().true_state();
}

// The case: the default scenario, released at 1.4 s, loses its feedback from sample 4400
// for 3000 samples (1 s) under the default damping reaction. The held velocity used to be damped
// for the whole second, +0.3 Nm, and the link turned 81 rad and left the outage at 137 rad/s;
// now nothing is commanded while the feedback is gone, and the frame, moving at about 39 rad/s
// when the feedback went, coasts to rest.
TEST(LongOutage, NothingIsCommandedWithoutFeedbackAndTheLinkCoastsToRest) {
  RigOptions options;
  options.drive.faults.add({SampleFaultKind::kDrop, 4400, 3000, 0.0});
  options.supervisor = [](SupervisorConfig& s) { s.clean_samples = 300; };  // the CLI's
  Rig<> rig(Backend::kSim, testing::rig_scenario(), options);
  rig.supervisor().request_enable();
  rig.run(4400);
  ASSERT_EQ(rig.supervisor().state(), SupervisorState::kActive);
  const SeaState at_loss = true_state(rig);
  ASSERT_GT(std::abs(at_loss.omega_h), 10.0) << "the frame must be moving for this test";
  double peak_torque = 0.0;
  double late_speed = 0.0;  // max |omega_h| over the outage's last 0.1 s
  for (int i = 0; i < 3000; ++i) {
    peak_torque = std::max(peak_torque, std::abs(rig.step().tau_command));
    if (i >= 2700) late_speed = std::max(late_speed, std::abs(true_state(rig).omega_h));
  }
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kSampleMissing);
  EXPECT_EQ(peak_torque, 0.0);
  EXPECT_LT(std::abs(true_state(rig).theta_h - at_loss.theta_h), 2.0 * kPi) << "under a turn";
  EXPECT_LT(late_speed, 0.2 * std::abs(at_loss.omega_h));
}

// Damping with the default limits, on the sim backend: zero on held samples (the repeated
// samples after the trip used to be damped with the last velocity) and over after
// reaction_damping_time (it used to last as long as the fault).
TEST(DampingReaction, IsZeroOnHeldSamples) {
  RigOptions options;
  options.drive.faults.add({SampleFaultKind::kRepeat, 200, 400, 0.0});
  Rig<> rig(Backend::kSim, testing::rig_scenario(), options);
  rig.supervisor().request_enable();
  rig.run(210);
  ASSERT_EQ(rig.supervisor().state(), SupervisorState::kFault);
  double peak = 0.0;
  for (int i = 0; i < 300; ++i) {
    const TraceRecord r = rig.step();
    if (r.fresh == 0) peak = std::max(peak, std::abs(r.tau_command));
  }
  EXPECT_EQ(peak, 0.0);
}

TEST(DampingReaction, EndsAfterTheDampingTime) {
  RigOptions options;
  options.drive.faults.add({SampleFaultKind::kDriveFault, 200, 1, 0.0});
  Rig<> rig(Backend::kSim, testing::rig_scenario(), options);
  rig.supervisor().request_enable();
  rig.run(200 + 1500 + 10);  // reaction_damping_time = 0.5 s by default
  ASSERT_EQ(rig.supervisor().state(), SupervisorState::kFault);
  int torque_periods = 0;
  for (int i = 0; i < 300; ++i) torque_periods += rig.step().tau_command != 0.0 ? 1 : 0;
  EXPECT_EQ(torque_periods, 0);
  EXPECT_FALSE(rig.hardware().enabled()) << "safe torque off";
}

// udp: the drive process dies mid-run. The loop sees no sample any more and must not push with
// the last velocity it had.
TEST(DriveKilled, TheLoopCommandsNothingAfterTheFeedbackStops) {
  Rig<> rig(Backend::kUdp, testing::rig_scenario(), {});
  rig.supervisor().request_enable();
  rig.run(500);
  ASSERT_EQ(rig.supervisor().state(), SupervisorState::kActive);
  rig.kill_drive();
  // A feedback packet already in flight may still arrive once; after it, nothing is fresh.
  int fresh = 0;
  double peak_without_feedback = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const TraceRecord r = rig.step();
    fresh += r.fresh;
    if (r.fresh == 0) {
      peak_without_feedback = std::max(peak_without_feedback, std::abs(r.tau_command));
    }
  }
  EXPECT_LE(fresh, 1);
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault);
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kSampleMissing);
  EXPECT_EQ(peak_without_feedback, 0.0);
  EXPECT_FALSE(rig.hardware().enabled()) << "the damping time is over: safe torque off";
}

}  // namespace
}  // namespace seaforce::rt
