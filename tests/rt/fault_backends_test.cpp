// Every SafetyFault is tripped through both hardware backends (the in-process plant and the UDP
// drive protocol against a DriveSimulator), with a real controller in the loop, and each trip
// latches, names the right first fault and applies the safe reaction.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <tuple>

#include "rt_rig.hpp"
#include "seaforce/rt/safety_fault.hpp"

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;
using testing::RigOptions;

constexpr int kFaultAt = 200;      // sample index of the injected fault (supervisor active by then)
constexpr int kMaxPeriods = 1200;  // every case trips well before this

/// A controller whose output turns NaN from a given update on: real controllers never do that
/// (they finalise their output), but the supervisor wraps *any* controller.
class NanAfter {
 public:
  NanAfter(AnyController inner, int after) : inner_(std::move(inner)), after_(after) {}
  void reset() noexcept { inner_.reset(); }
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
};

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
      return sample_fault(fault, SampleFaultKind::kDrop, 20, 0.0);
    case SafetyFault::kSampleRepeated:
      return sample_fault(fault, SampleFaultKind::kRepeat, 20, 0.0);
    case SafetyFault::kSampleStale:
      return sample_fault(fault, SampleFaultKind::kFreezeTimestamp, 20, 0.0);
    case SafetyFault::kSequenceJump:
      return sample_fault(fault, SampleFaultKind::kSequenceJump, 1, 1000.0);
    case SafetyFault::kEncoderSpike:
      return sample_fault(fault, SampleFaultKind::kEncoderSpike, 20, 100000.0);
    case SafetyFault::kInputNotFinite:
      return sample_fault(fault, SampleFaultKind::kNotFinite, 1, 0.0);
    case SafetyFault::kMotorVelocity:
      return sample_fault(fault, SampleFaultKind::kMotorVelocity, 1, 500.0);
    case SafetyFault::kLinkVelocity:
      return sample_fault(fault, SampleFaultKind::kLinkVelocity, 1, -500.0);
    case SafetyFault::kSpringDeflection:
      // 50 counts per sample stays under the spike bound; it passes 2.9 rad after ~185 samples.
      return sample_fault(fault, SampleFaultKind::kEncoderDrift, 400, 50.0);
    case SafetyFault::kDriveFault:
      return sample_fault(fault, SampleFaultKind::kDriveFault, 1, 0.0);
    case SafetyFault::kDeadlineMissed:
      return {fault, nullptr, [](int i) {
                CycleTiming t;
                if (i == kFaultAt) t.lateness_ns = 20'000'000;  // a 20 ms stall
                return t;
              }};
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
  }
  return {fault, nullptr, nullptr};
}

class FaultThroughBackend
    : public ::testing::TestWithParam<std::tuple<SafetyFault, Backend, SafeReaction>> {};

TEST_P(FaultThroughBackend, TripsLatchesAndReacts) {
  const auto [fault, backend, reaction] = GetParam();
  const FaultCase c = case_for(fault);
  RigOptions options;
  if (c.setup) c.setup(options);
  auto edit = options.supervisor;
  options.supervisor = [edit, reaction = reaction](SupervisorConfig& s) {
    s.reaction = reaction;
    if (edit) edit(s);
  };
  const Scenario scenario = testing::rig_scenario();

  auto run_case = [&](auto& rig) {
    rig.supervisor().request_enable();
    bool was_active = false;
    TraceRecord last;
    const int periods = rig.run_until(
        [&](const TraceRecord& r) {
          last = r;
          was_active = was_active || r.state == static_cast<std::uint8_t>(SupervisorState::kActive);
          return r.state == static_cast<std::uint8_t>(SupervisorState::kFault);
        },
        kMaxPeriods, c.timing);
    EXPECT_LT(periods, kMaxPeriods) << "no trip";
    EXPECT_TRUE(was_active) << "the supervisor must have been active before the fault";
    EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault);
    EXPECT_TRUE(rig.supervisor().latched().has(fault)) << to_string(rig.supervisor().latched());
    ASSERT_TRUE(rig.supervisor().first_fault().has_value());
    EXPECT_EQ(*rig.supervisor().first_fault(), fault)
        << "first " << to_string(*rig.supervisor().first_fault());
    EXPECT_GE(rig.supervisor().counters().condition_cycles[static_cast<std::size_t>(fault)], 1u);

    // The reaction holds on the following periods and the output stays finite and capped.
    for (int i = 0; i < 30; ++i) last = rig.step();
    EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault) << "faults latch";
    const SupervisorConfig& cfg = rig.supervisor().config();
    EXPECT_TRUE(std::isfinite(last.tau_command));
    if (reaction == SafeReaction::kZeroTorque) {
      EXPECT_EQ(last.tau_command, 0.0);
      EXPECT_FALSE(rig.hardware().enabled());
    } else {
      EXPECT_LE(std::abs(last.tau_command), cfg.reaction_torque_cap + 1e-12);
      EXPECT_NEAR(
          last.tau_command,
          std::isfinite(last.omega_m)
              ? clamp_symmetric(-cfg.reaction_damping * last.omega_m, cfg.reaction_torque_cap)
              : 0.0,
          1e-12);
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
                                            ::testing::Values(SafeReaction::kDamping)),
                         case_name);

// The zero-torque reaction, checked on a representative subset.
INSTANTIATE_TEST_SUITE_P(ZeroTorqueReaction, FaultThroughBackend,
                         ::testing::Combine(::testing::Values(SafetyFault::kSampleMissing,
                                                              SafetyFault::kEncoderSpike,
                                                              SafetyFault::kDriveFault),
                                            ::testing::Values(Backend::kSim, Backend::kUdp),
                                            ::testing::Values(SafeReaction::kZeroTorque)),
                         case_name);

}  // namespace
}  // namespace seaforce::rt
