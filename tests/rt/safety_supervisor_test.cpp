// The supervisor on its own, fed synthetic samples: every lifecycle transition, the latching and
// clearing rules, spike rejection, and a bounded, allocation-free output whatever the input.

#include "seaforce/rt/safety_supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "seaforce/core/config_error.hpp"
#include "seaforce/sim/scenario.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce::rt {
namespace {

constexpr double kPeriod = 1.0 / 3000.0;
constexpr std::uint64_t kPeriodNs = 333333;

/// A drive that produces clean, slowly moving samples; tests corrupt them as they like.
class FakeDrive {
 public:
  SensorSample next() {
    ++index_;
    SensorSample s;
    s.sequence = static_cast<std::uint32_t>(index_);
    s.timestamp_ns = index_ * kPeriodNs;
    s.motor_counts = static_cast<std::uint32_t>(index_ / 10);  // a slow drift
    s.link_counts = 0;
    s.motor_velocity = 0.01;
    s.link_velocity = 0.0;
    s.drive_status = enabled ? kFeedbackEnabled : 0;
    return s;
  }
  bool enabled = true;

 private:
  std::uint64_t index_ = 0;
};

ControllerOutput output(double tau_m) {
  ControllerOutput out;
  out.tau_m = tau_m;
  out.w = 0.0;
  return out;
}

SupervisorConfig small_config() {
  SupervisorConfig c;
  c.clean_samples = 10;
  return c;
}

class Supervisor : public ::testing::Test {
 protected:
  Supervisor() : supervisor(small_config(), kPeriod) {}

  /// One period with a fresh sample and the given controller output.
  SupervisedCommand cycle(const ControllerOutput& out = output(0.1)) {
    const SensorSample s = drive.next();
    supervisor.check_input(ReadStatus::kSample, s, {});
    return supervisor.check_output(out);
  }
  SupervisedCommand cycle_with(const SensorSample& s, const CycleTiming& t = {}) {
    supervisor.check_input(ReadStatus::kSample, s, t);
    return supervisor.check_output(output(0.1));
  }
  void run_clean(int n) {
    for (int i = 0; i < n; ++i) cycle();
  }

  FakeDrive drive;
  SafetySupervisor supervisor;
};

TEST_F(Supervisor, StartsDisabledWithZeroTorqueAndThePowerStageOff) {
  const SupervisedCommand c = cycle();
  EXPECT_EQ(supervisor.state(), SupervisorState::kDisabled);
  EXPECT_EQ(c.torque, 0.0);
  EXPECT_FALSE(c.enable);
}

TEST_F(Supervisor, EnablingBecomesActiveAfterACleanRun) {
  ASSERT_TRUE(supervisor.request_enable());
  EXPECT_EQ(supervisor.state(), SupervisorState::kEnabling);
  for (int i = 0; i < 9; ++i) {
    const SupervisedCommand c = cycle();
    EXPECT_EQ(supervisor.state(), SupervisorState::kEnabling) << i;
    EXPECT_EQ(c.torque, 0.0) << "no torque while enabling";
    EXPECT_TRUE(c.enable) << "the power stage is on while enabling";
  }
  cycle();
  EXPECT_EQ(supervisor.state(), SupervisorState::kActive);
  EXPECT_TRUE(supervisor.just_activated());
  const SupervisedCommand c = cycle(output(0.1));
  EXPECT_FALSE(supervisor.just_activated());
  EXPECT_DOUBLE_EQ(c.torque, 0.1);
}

TEST_F(Supervisor, EnablingWaitsForTheDriveToReportEnabledThenFaults) {
  drive.enabled = false;
  supervisor.request_enable();
  const int timeout = supervisor.config().drive_enable_timeout;
  for (int i = 0; i < timeout; ++i) cycle();
  EXPECT_EQ(supervisor.state(), SupervisorState::kEnabling) << "clean, but the drive is off";
  cycle();
  EXPECT_EQ(supervisor.state(), SupervisorState::kFault);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kDriveFault);
}

TEST_F(Supervisor, AFaultWhileEnablingLatches) {
  supervisor.request_enable();
  cycle();
  SensorSample s = drive.next();
  s.link_velocity = std::numeric_limits<double>::infinity();
  cycle_with(s);
  EXPECT_EQ(supervisor.state(), SupervisorState::kFault);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kInputNotFinite);
}

TEST_F(Supervisor, FaultsSeenWhileDisabledDoNotLatchButHoldBackEnabling) {
  SensorSample s = drive.next();
  s.motor_velocity = 1000.0;
  cycle_with(s);
  EXPECT_EQ(supervisor.state(), SupervisorState::kDisabled);
  EXPECT_TRUE(supervisor.latched().empty());
  EXPECT_TRUE(supervisor.conditions().has(SafetyFault::kMotorVelocity));
  EXPECT_EQ(supervisor.clean_run(), 0u);
}

TEST_F(Supervisor, ActiveToFaultLatchesAndKeepsTheReaction) {
  supervisor.request_enable();
  run_clean(10);
  ASSERT_EQ(supervisor.state(), SupervisorState::kActive);
  SensorSample s = drive.next();
  s.motor_velocity = 150.0;  // above 100 rad/s
  const SupervisedCommand c = cycle_with(s);
  EXPECT_EQ(supervisor.state(), SupervisorState::kFault);
  EXPECT_TRUE(supervisor.latched().has(SafetyFault::kMotorVelocity));
  // Damping reaction: -b omega, capped.
  EXPECT_DOUBLE_EQ(c.torque, -supervisor.config().reaction_torque_cap);
  EXPECT_TRUE(c.enable);
  // The condition is gone, the fault is not.
  run_clean(50);
  EXPECT_EQ(supervisor.state(), SupervisorState::kFault);
  EXPECT_EQ(supervisor.counters().fault_trips, 1u);
}

TEST_F(Supervisor, ClearNeedsACleanRunThenReturnsToDisabled) {
  supervisor.request_enable();
  run_clean(10);
  SensorSample s = drive.next();
  s.motor_velocity = 150.0;
  cycle_with(s);
  ASSERT_EQ(supervisor.state(), SupervisorState::kFault);
  run_clean(5);
  EXPECT_FALSE(supervisor.request_clear()) << "only 5 of 10 clean samples";
  EXPECT_EQ(supervisor.counters().clears_rejected, 1u);
  EXPECT_FALSE(supervisor.request_enable()) << "a latched fault cannot be enabled over";
  EXPECT_FALSE(supervisor.request_disable()) << "nor disabled away";
  run_clean(5);
  EXPECT_TRUE(supervisor.request_clear());
  EXPECT_EQ(supervisor.state(), SupervisorState::kDisabled);
  EXPECT_TRUE(supervisor.latched().empty());
  EXPECT_FALSE(supervisor.first_fault().has_value());
  // And round again.
  EXPECT_TRUE(supervisor.request_enable());
  run_clean(10);
  EXPECT_EQ(supervisor.state(), SupervisorState::kActive);
}

TEST_F(Supervisor, ClearOutsideFaultIsRejected) {
  EXPECT_FALSE(supervisor.request_clear());
  supervisor.request_enable();
  EXPECT_FALSE(supervisor.request_clear());
}

TEST_F(Supervisor, DisableFromEnablingAndFromActive) {
  supervisor.request_enable();
  cycle();
  EXPECT_TRUE(supervisor.request_disable());
  EXPECT_EQ(supervisor.state(), SupervisorState::kDisabled);
  supervisor.request_enable();
  run_clean(10);
  ASSERT_EQ(supervisor.state(), SupervisorState::kActive);
  EXPECT_TRUE(supervisor.request_disable());
  EXPECT_EQ(supervisor.state(), SupervisorState::kDisabled);
  EXPECT_EQ(cycle().torque, 0.0);
}

TEST_F(Supervisor, EnableIsIgnoredUnlessDisabled) {
  EXPECT_TRUE(supervisor.request_enable());
  EXPECT_FALSE(supervisor.request_enable());
  run_clean(10);
  EXPECT_FALSE(supervisor.request_enable());
}

TEST_F(Supervisor, ZeroTorqueReactionTurnsThePowerStageOff) {
  SupervisorConfig c = small_config();
  c.reaction = SafeReaction::kZeroTorque;
  supervisor.configure(c, kPeriod);
  supervisor.request_enable();
  run_clean(10);
  SensorSample s = drive.next();
  s.motor_velocity = kNaN;
  const SupervisedCommand out = cycle_with(s);
  EXPECT_EQ(out.torque, 0.0);
  EXPECT_FALSE(out.enable);
}

TEST_F(Supervisor, ASingleEncoderSpikeIsRejectedAndTheAngleHeld) {
  supervisor.request_enable();
  run_clean(10);
  const double held = supervisor.measurement().theta_m;
  SensorSample s = drive.next();
  s.motor_counts += 50000;  // ~15.7 rad in one period
  cycle_with(s);
  EXPECT_EQ(supervisor.state(), SupervisorState::kActive);
  EXPECT_EQ(supervisor.counters().spikes_rejected, 1u);
  EXPECT_FALSE(supervisor.measurement().fresh);
  EXPECT_DOUBLE_EQ(supervisor.measurement().theta_m, held);
  cycle();
  EXPECT_TRUE(supervisor.measurement().fresh);
  EXPECT_NEAR(supervisor.measurement().theta_m, held, 1e-3);
}

// A sustained offset (the 1200 counts of 20000: 0.377 rad) used to pass on the third
// sample, when the bound (4 times the velocity limit times the elapsed time) had grown past it:
// 377 rad/s of implied motion, accepted. Now no elapsed time makes it plausible before the 4th
// rejection in a row trips encoder_spike, and the angle is held until then.
TEST_F(Supervisor, AnEncoderOffsetIsNeverTakenAsMotionAndTripsOnTheFourthRejection) {
  supervisor.request_enable();
  run_clean(10);
  ASSERT_EQ(supervisor.state(), SupervisorState::kActive);
  const double held = supervisor.measurement().theta_m;
  const int limit = supervisor.config().spike_limit;
  for (int i = 0; i <= limit; ++i) {
    SensorSample s = drive.next();
    s.motor_counts += 1200;
    const SupervisedCommand out = cycle_with(s);
    EXPECT_FALSE(supervisor.measurement().fresh) << "sample " << i << " taken as motion";
    EXPECT_DOUBLE_EQ(supervisor.measurement().theta_m, held);
    if (i < limit) {
      EXPECT_EQ(supervisor.state(), SupervisorState::kActive) << "sample " << i;
      EXPECT_EQ(out.torque, 0.0);
    }
  }
  EXPECT_EQ(supervisor.state(), SupervisorState::kFault);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kEncoderSpike);
  EXPECT_EQ(supervisor.counters().spikes_rejected, static_cast<std::uint64_t>(limit) + 1);
}

// A step within the velocity limit is motion: 100 rad/s for one period is 106 counts.
TEST_F(Supervisor, AStepWithinTheVelocityLimitIsAccepted) {
  supervisor.request_enable();
  run_clean(10);
  SensorSample s = drive.next();
  const double counts_per_rad = 20000.0 / (2.0 * kPi);
  s.motor_counts += static_cast<std::uint32_t>(0.9 * 100.0 * kPeriod * counts_per_rad);
  cycle_with(s);
  EXPECT_TRUE(supervisor.measurement().fresh);
  EXPECT_EQ(supervisor.counters().spikes_rejected, 0u);
}

// The feedback answers a command older than max_feedback_age: not used (zero torque), and
// feedback_latency on the latency_limit + 1st such sample in a row. A sample within the bound
// is used, and resets the count.
TEST_F(Supervisor, ASampleAnsweringAnOldCommandIsNotUsedAndTripsAfterTheDebounce) {
  supervisor.request_enable();
  run_clean(10);
  const int age = supervisor.config().max_feedback_age;
  SensorSample within_bound = drive.next();
  within_bound.command_age = static_cast<std::uint32_t>(age);
  EXPECT_NE(cycle_with(within_bound).torque, 0.0);
  EXPECT_TRUE(supervisor.measurement().fresh);
  const int limit = supervisor.config().latency_limit;
  for (int i = 0; i <= limit; ++i) {
    SensorSample s = drive.next();
    s.command_age = static_cast<std::uint32_t>(age + 1);
    const SupervisedCommand out = cycle_with(s);
    EXPECT_FALSE(supervisor.measurement().fresh);
    EXPECT_EQ(out.torque, 0.0) << "sample " << i;
    if (i < limit) EXPECT_EQ(supervisor.state(), SupervisorState::kActive) << "sample " << i;
  }
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kFeedbackLatency);
  EXPECT_EQ(supervisor.counters().late, static_cast<std::uint64_t>(limit) + 1);
}

TEST_F(Supervisor, RepeatedSequenceNumbersAreNotNewData) {
  supervisor.request_enable();
  run_clean(10);
  const SensorSample s = drive.next();
  cycle_with(s);
  const int limit = supervisor.config().repeat_limit;
  for (int i = 0; i < limit; ++i) {
    cycle_with(s);
    EXPECT_FALSE(supervisor.measurement().fresh);
    EXPECT_EQ(supervisor.state(), SupervisorState::kActive);
  }
  cycle_with(s);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kSampleRepeated);
  EXPECT_EQ(supervisor.counters().repeated, static_cast<std::uint64_t>(limit) + 1);
}

TEST_F(Supervisor, StaleSampleIsDetectedWithinAFewCycles) {
  supervisor.request_enable();
  run_clean(10);
  SensorSample frozen = drive.next();
  cycle_with(frozen);
  int cycles = 0;
  while (supervisor.state() != SupervisorState::kFault && cycles < 100) {
    SensorSample s = drive.next();
    s.timestamp_ns = frozen.timestamp_ns;  // the sequence advances, the drive clock does not
    cycle_with(s);
    ++cycles;
  }
  EXPECT_EQ(cycles, supervisor.config().stale_limit + 1);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kSampleStale);
}

TEST_F(Supervisor, MissingSamplesTripAfterTheLimitAndHoldTheMeasurement) {
  supervisor.request_enable();
  run_clean(10);
  const double held = supervisor.measurement().theta_m;
  const int limit = supervisor.config().missing_limit;
  for (int i = 0; i <= limit; ++i) {
    supervisor.check_input(ReadStatus::kNoSample, SensorSample{}, {});
    supervisor.check_output(ControllerOutput{});
    EXPECT_DOUBLE_EQ(supervisor.measurement().theta_m, held);
  }
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kSampleMissing);
}

TEST_F(Supervisor, WatchdogTripsOnOverrunsInARow) {
  supervisor.request_enable();
  run_clean(10);
  const int limit = supervisor.config().overrun_limit;
  CycleTiming late{1000, true};
  for (int i = 0; i < limit; ++i) cycle_with(drive.next(), late);
  EXPECT_EQ(supervisor.state(), SupervisorState::kActive);
  cycle_with(drive.next(), late);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kDeadlineMissed);
}

TEST_F(Supervisor, ControllerStatusFlagsAreAnAnomaly) {
  supervisor.request_enable();
  run_clean(10);
  ControllerOutput out = output(0.1);
  out.status.set(kStatusStateClamped);
  cycle(out);
  EXPECT_EQ(supervisor.first_fault(), SafetyFault::kControllerAnomaly);
}

TEST_F(Supervisor, SlewAndTorqueLimitsAlwaysApply) {
  supervisor.request_enable();
  run_clean(10);
  const double step = supervisor.config().slew_limit * kPeriod;  // 1.67 Nm per period
  const double limit = supervisor.config().torque_limit;         // 2 Nm
  // The clean run left 0.1 Nm on the drive.
  EXPECT_NEAR(cycle(output(100.0)).torque, 0.1 + step, 1e-12);
  EXPECT_DOUBLE_EQ(cycle(output(100.0)).torque, limit);
  EXPECT_NEAR(cycle(output(-100.0)).torque, limit - step, 1e-12);
  EXPECT_NEAR(cycle(output(-100.0)).torque, limit - 2 * step, 1e-12);
  EXPECT_DOUBLE_EQ(cycle(output(-100.0)).torque, -limit);
  EXPECT_DOUBLE_EQ(cycle(output(0.5)).torque, -limit + step);
  EXPECT_GT(supervisor.counters().torque_clamped, 0u);
  EXPECT_GT(supervisor.counters().slew_limited, 0u);
}

TEST_F(Supervisor, OutputIsFiniteBoundedAndAllocationFreeWhateverTheInput) {
  supervisor.request_enable();
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> wild(-1e6, 1e6);
  const double specials[] = {kNaN, kInf, -kInf, 1e308, -1e308, 0.0};
  testing::AllocationCounter allocations;
  for (int i = 0; i < 20000; ++i) {
    SensorSample s;
    s.sequence = static_cast<std::uint32_t>(random());
    s.timestamp_ns = random();
    s.motor_counts = static_cast<std::uint32_t>(random());
    s.link_counts = static_cast<std::uint32_t>(random());
    s.motor_velocity = i % 7 == 0 ? specials[i % 6] : wild(random);
    s.link_velocity = i % 11 == 0 ? specials[i % 6] : wild(random) * 1e-4;
    s.applied_torque = wild(random);
    s.drive_status = static_cast<std::uint16_t>(random());
    const ReadStatus status = i % 5 == 0 ? ReadStatus::kNoSample : ReadStatus::kSample;
    supervisor.check_input(status, s,
                           {static_cast<std::int64_t>(random() % 10'000'000), i % 3 == 0});
    ControllerOutput out;
    out.tau_m = i % 13 == 0 ? specials[i % 6] : wild(random);
    out.w = wild(random);
    out.status.flags = static_cast<std::uint16_t>(i % 17 == 0 ? random() : 0);
    const SupervisedCommand c = supervisor.check_output(out);
    ASSERT_TRUE(std::isfinite(c.torque));
    ASSERT_LE(std::abs(c.torque), supervisor.config().torque_limit);
    if (i % 1000 == 0) {
      supervisor.request_clear();
      supervisor.request_enable();
    }
  }
  EXPECT_EQ(allocations.allocations(), 0u);
}

TEST(SupervisorConfig, DefaultsAreValidAndFollowTheScenario) {
  EXPECT_FALSE(SupervisorConfig{}.validate().has_value());
  Scenario s;
  s.controller.torque_limit() = 1.0;
  const SupervisorConfig c = supervisor_config_for(s, EncoderSpec{});
  EXPECT_DOUBLE_EQ(c.torque_limit, 1.0);
  EXPECT_NEAR(c.max_deflection, 1.5 / 1.04, 1e-12);
  EXPECT_DOUBLE_EQ(c.max_sliding_variable, 600.0);
  EXPECT_FALSE(c.validate().has_value());
}

TEST(SupervisorConfig, RejectsBadValuesNamingTheField) {
  SupervisorConfig c;
  c.reaction_torque_cap = 5.0;  // above the torque limit
  ASSERT_TRUE(c.validate().has_value());
  EXPECT_NE(c.validate()->find("supervisor.reaction_torque_cap"), std::string::npos);
  SafetySupervisor s;
  EXPECT_THROW(s.configure(c, kPeriod), ConfigError);
  c = SupervisorConfig{};
  c.encoders.counter_bits = 40;
  EXPECT_NE(c.validate()->find("supervisor.encoders.counter_bits"), std::string::npos);
}

TEST(SafetyFaultNames, EveryFaultHasAUniqueNameThatParsesBack) {
  for (const SafetyFault f : kAllSafetyFaults) {
    EXPECT_NE(to_string(f), "unknown");
    EXPECT_EQ(parse_safety_fault(to_string(f)), f);
  }
  FaultSet set;
  set.set(SafetyFault::kEncoderSpike);
  set.set(SafetyFault::kDriveFault);
  EXPECT_EQ(to_string(set), "encoder_spike|drive_fault");
  EXPECT_EQ(to_string(FaultSet{}), "none");
  EXPECT_EQ(set.first(), SafetyFault::kEncoderSpike);
}

}  // namespace
}  // namespace seaforce::rt
