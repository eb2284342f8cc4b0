// The oscillation check: it catches an unstable loop (a PID with P = 1000 on the shipped
// hold-and-release scenario) within 0.2 s at 3 kHz, on both backends, although the controller
// clamps its own output so that the supervisor never clamps; and it stays quiet on every shipped
// scenario with every controller, SM's switching included, while the same runs with an injected
// sensor fault do trip it.

#include "seaforce/rt/oscillation_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "rt_rig.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"
#ifdef SEAFORCE_CONFIGS_DIR
#include "seaforce/config/scenario_yaml.hpp"
#endif

namespace seaforce::rt {
namespace {

using testing::Backend;
using testing::Rig;
using testing::RigOptions;

OscillationLimits limits() {
  OscillationLimits l;
  l.torque_limit = 2.0;
  return l;
}

TEST(OscillationDetector, BangBangBetweenTheLimitsTrips) {
  OscillationDetector d;
  d.configure(limits());
  // +-2 Nm, 40 samples per half-cycle: the p = 1000 PID's pattern.
  int tripped_at = -1;
  for (int i = 0; i < 600 && tripped_at < 0; ++i) {
    const double torque = (i / 40) % 2 == 0 ? 2.0 : -2.0;
    if (d.update(torque, kNaN)) tripped_at = i;
  }
  // Four reversals need 160 samples; half of the 600-sample window saturated needs 300.
  EXPECT_EQ(tripped_at, 299);
}

TEST(OscillationDetector, ALimitHeldWithOneSignDoesNotTrip) {
  OscillationDetector d;
  d.configure(limits());
  for (int i = 0; i < 6000; ++i) EXPECT_FALSE(d.update(2.0, 0.0)) << i;
  EXPECT_EQ(d.reversals_in_window(), 0);
}

TEST(OscillationDetector, SwitchingBelowTheLimitDoesNotTrip) {
  OscillationDetector d;
  d.configure(limits());
  // SM-like chattering: the sign flips every sample, well inside the limit.
  for (int i = 0; i < 6000; ++i) EXPECT_FALSE(d.update(i % 2 == 0 ? 1.5 : -1.5, 0.0)) << i;
  EXPECT_EQ(d.saturated_in_window(), 0);
}

TEST(OscillationDetector, AGrowingErrorOscillationTripsBeforeItSaturates) {
  OscillationDetector d;
  d.configure(limits());
  // 30 Hz, amplitude 0.25 Nm growing 20 % per half-cycle; the command stays at 0.5 Nm.
  const double dt = 1.0 / 3000.0;
  int tripped_at = -1;
  for (int i = 0; i < 3000 && tripped_at < 0; ++i) {
    const double t = i * dt;
    const double amplitude = 0.25 * std::pow(1.2, std::floor(t * 60.0));
    if (d.update(0.5, amplitude * std::sin(2.0 * kPi * 30.0 * t))) tripped_at = i;
  }
  // The fourth growing half-cycle ends at the fifth zero crossing after the first: 5/60 s.
  ASSERT_GE(tripped_at, 0);
  EXPECT_LE(tripped_at, 300);
  EXPECT_GE(d.growing_half_cycles(), 4);
}

TEST(OscillationDetector, DecayingRingingAndNoiseDoNotTrip) {
  OscillationDetector d;
  d.configure(limits());
  const double dt = 1.0 / 3000.0;
  std::uint32_t state = 12345;
  for (int i = 0; i < 30000; ++i) {
    const double t = i * dt;
    state = state * 1664525u + 1013904223u;
    const double noise = (static_cast<double>(state >> 8) / 16777216.0 - 0.5) * 0.15;
    // A step response ringing down from 1.5 Nm at 20 Hz, then noise of +-0.075 Nm.
    const double ringing = 1.5 * std::exp(-t * 3.0) * std::cos(2.0 * kPi * 20.0 * t);
    EXPECT_FALSE(d.update(0.5, ringing + noise)) << i;
  }
}

TEST(OscillationDetector, NonFiniteInputsAreIgnored) {
  OscillationDetector d;
  d.configure(limits());
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(d.update(i % 2 ? kNaN : kInf, i % 3 ? kNaN : -kInf));
  }
}

/// The shipped hold-and-release scenario with a PID whose P gain is 100 times too high.
Scenario unstable_pid() {
  Scenario s = testing::rig_scenario();
  s.controller.set_kind(ControllerKind::kPid);
  s.controller.parameters<PassivePidController::Parameters>().p_gain = 1000.0;
  return s;
}

class UnstableLoopOn : public ::testing::TestWithParam<Backend> {};

TEST_P(UnstableLoopOn, TripsOscillationWithinTwoTenthsOfASecond) {
  Rig<> rig(GetParam(), unstable_pid(), {});
  rig.supervisor().request_enable();
  int active_at = -1;
  int fault_at = -1;
  double peak_velocity = 0.0;
  for (int i = 0; i < 3000 && fault_at < 0; ++i) {
    const TraceRecord r = rig.step();
    if (r.state == static_cast<std::uint8_t>(SupervisorState::kActive) && active_at < 0) {
      active_at = i;
    }
    if (r.state == static_cast<std::uint8_t>(SupervisorState::kFault)) fault_at = i;
    peak_velocity = std::max(peak_velocity, std::abs(r.omega_m));
  }
  ASSERT_GE(active_at, 0);
  ASSERT_GE(fault_at, 0) << "the unstable loop was never stopped";
  EXPECT_EQ(rig.supervisor().first_fault(), SafetyFault::kOscillation)
      << to_string(rig.supervisor().latched());
  // 0.2 s at 3 kHz from the first active period.
  EXPECT_LE(fault_at - active_at, 600);
  // Stopped well before the velocity limit (100 rad/s) that used to catch it, after about 4 s.
  EXPECT_LT(peak_velocity, 75.0);
  // The supervisor itself never clamped: the controller saturated its own output.
  EXPECT_EQ(rig.supervisor().counters().torque_clamped, 0u);
}

std::string backend_case(const ::testing::TestParamInfo<Backend>& param) {
  return testing::backend_name(param.param);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, UnstableLoopOn,
                         ::testing::Values(Backend::kSim, Backend::kUdp), backend_case);

#ifdef SEAFORCE_CONFIGS_DIR
struct HealthyCase {
  std::string config;
  ControllerKind kind;
};

std::vector<HealthyCase> healthy_cases() {
  std::vector<HealthyCase> cases;
  for (const auto& entry : std::filesystem::directory_iterator(SEAFORCE_CONFIGS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    for (int k = 0; k <= static_cast<int>(ControllerKind::kAdaptive); ++k) {
      const auto kind = static_cast<ControllerKind>(k);
      // The paper's unstable case, on purpose: SM with a zero switching gain and a torque
      // constant 5 % off diverges (Section 5.1); see UnstableShippedScenario below.
      if (name == "zero_gain_mismatch" && kind == ControllerKind::kSm) continue;
      cases.push_back({name, kind});
    }
  }
  return cases;
}

class ShippedScenario : public ::testing::TestWithParam<HealthyCase> {};

Scenario shipped(const std::string& config, ControllerKind kind) {
  Scenario s = load_scenario(std::filesystem::path(SEAFORCE_CONFIGS_DIR) / (config + ".yaml"));
  s.controller.set_kind(kind);
  return s;
}

// Up to 6 s of each shipped scenario with each controller through the sim backend: no fault at
// all, in particular neither oscillation nor sustained saturation. The adaptive law's
// rate-limited adaptation step raises kStatusStateClamped at the impacts of impact.yaml, which
// the default anomaly_flags treat as an anomaly; it is left out here so that the oscillation
// check sees that run whole.
TEST_P(ShippedScenario, RunsWithoutAFault) {
  const HealthyCase& c = GetParam();
  RigOptions options;
  options.supervisor = [](SupervisorConfig& s) {
    s.anomaly_flags = kStatusInvalidInput | kStatusNonFiniteOutput;
  };
  const Scenario scenario = shipped(c.config, c.kind);
  Rig<> rig(Backend::kSim, scenario, options);
  rig.supervisor().request_enable();
  const int periods = static_cast<int>(
      std::lround(std::min(scenario.sim.duration, 6.0) * scenario.sim.control_rate));
  for (int i = 0; i < periods; ++i) {
    (void)rig.step();
    ASSERT_TRUE(rig.supervisor().latched().empty())
        << "period " << i << ": " << to_string(rig.supervisor().latched());
  }
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kActive);
}

// The pair of RunsWithoutAFault: a supervisor that never tripped would pass it. The same
// scenario, controller and supervisor, with each sensor fault the drive can inject, must trip
// that very fault within its stated delay (docs/realtime.md), and then hold the safe reaction's
// worst case: -b omega_m capped on a fresh velocity, zero on a held one.
struct InjectedFault {
  SafetyFault fault;
  SampleFaultKind kind;
  std::uint64_t length;
  double magnitude;
  int max_delay;  ///< periods from the injection to the trip
};

// The supervisor's defaults state the delays: missing_limit periods without a sample (30, see
// bench/missing_limit_availability.sh), three repeated, stale or rejected samples in a row.
constexpr int kMissingLimit = SupervisorConfig{}.missing_limit;
constexpr InjectedFault kInjectedFaults[] = {
    {SafetyFault::kSampleMissing, SampleFaultKind::kDrop, kMissingLimit + 10, 0.0, kMissingLimit},
    {SafetyFault::kSampleRepeated, SampleFaultKind::kRepeat, 20, 0.0, 3},
    {SafetyFault::kSampleStale, SampleFaultKind::kFreezeTimestamp, 20, 0.0, 3},
    {SafetyFault::kSequenceJump, SampleFaultKind::kSequenceJump, 1, 1000.0, 0},
    {SafetyFault::kEncoderSpike, SampleFaultKind::kEncoderSpike, 20, 100000.0, 3},
    {SafetyFault::kInputNotFinite, SampleFaultKind::kNotFinite, 1, 0.0, 0},
    {SafetyFault::kMotorVelocity, SampleFaultKind::kMotorVelocity, 1, 500.0, 0},
    {SafetyFault::kLinkVelocity, SampleFaultKind::kLinkVelocity, 1, -500.0, 0},
    {SafetyFault::kDriveFault, SampleFaultKind::kDriveFault, 1, 0.0, 0},
};

TEST_P(ShippedScenario, TripsOnEveryInjectedSensorFault) {
  constexpr int kInjectAt = 600;  // 0.2 s: active since period 30
  const HealthyCase& c = GetParam();
  const Scenario scenario = shipped(c.config, c.kind);
  for (const InjectedFault& f : kInjectedFaults) {
    SCOPED_TRACE(std::string(to_string(f.fault)));
    RigOptions options;
    options.supervisor = [](SupervisorConfig& s) {
      s.anomaly_flags = kStatusInvalidInput | kStatusNonFiniteOutput;
    };
    options.drive.faults.add({f.kind, kInjectAt, f.length, f.magnitude});
    Rig<> rig(Backend::kSim, scenario, options);
    rig.supervisor().request_enable();
    TraceRecord last;
    rig.run_until(
        [&](const TraceRecord& r) {
          last = r;
          return r.state == static_cast<std::uint8_t>(SupervisorState::kFault);
        },
        kInjectAt + 100);
    ASSERT_EQ(rig.supervisor().state(), SupervisorState::kFault) << "never tripped";
    ASSERT_TRUE(rig.supervisor().first_fault().has_value());
    EXPECT_EQ(*rig.supervisor().first_fault(), f.fault)
        << "first " << to_string(*rig.supervisor().first_fault());
    EXPECT_GE(static_cast<int>(last.cycle), kInjectAt) << "tripped before the fault";
    EXPECT_LE(static_cast<int>(last.cycle) - kInjectAt, f.max_delay) << "detected late";
    testing::expect_reaction_bounds(last, rig.supervisor(), rig.hardware().enabled());
    for (int i = 0; i < 200; ++i) {
      last = rig.step();
      testing::expect_reaction_bounds(last, rig.supervisor(), rig.hardware().enabled());
    }
    EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault) << "faults latch";
  }
}

TEST(UnstableShippedScenario, SmWithZeroGainIsStopped) {
  Rig<> rig(Backend::kSim, shipped("zero_gain_mismatch", ControllerKind::kSm), {});
  rig.supervisor().request_enable();
  rig.run(18000);
  EXPECT_EQ(rig.supervisor().state(), SupervisorState::kFault);
}

std::string healthy_case(const ::testing::TestParamInfo<HealthyCase>& param) {
  return param.param.config + "_" + std::string(to_string(param.param.kind));
}

INSTANTIATE_TEST_SUITE_P(EveryControllerOnEveryConfig, ShippedScenario,
                         ::testing::ValuesIn(healthy_cases()), healthy_case);
#endif

}  // namespace
}  // namespace seaforce::rt
