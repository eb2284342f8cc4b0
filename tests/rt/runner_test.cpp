// The real-time runner with its threads: it runs at 3 kHz for seconds and counts what it did
// (never asserting wall-clock figures), takes new parameters and lifecycle requests while
// running, writes its trace, and allocates nothing per period.

#include "seaforce/rt/runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "seaforce/rt/drive_simulator.hpp"
#include "seaforce/rt/realtime_thread.hpp"
#include "seaforce/rt/sim_actuator.hpp"
#include "seaforce/rt/udp_actuator.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce::rt {
namespace {

using Factory = Runner<AnyController>::Factory;

Factory factory_for(const Scenario& s) {
  const double dt = s.sim.control_period();
  return [dt](const ControllerConfig& c) { return make_controller(c, dt); };
}

SupervisorConfig lenient(const Scenario& s, const EncoderSpec& e) {
  SupervisorConfig c = supervisor_config_for(s, e);
  // A shared VM without a real-time kernel stalls for milliseconds now and then: the watchdog
  // is tested elsewhere, here it must not stop the run.
  c.watchdog_timeout = 1.0;
  c.overrun_limit = 1'000'000;
  c.clean_samples = 30;
  return c;
}

/// A lenient run of `duration` seconds without locking memory.
RunReport run_unlocked(ActuatorInterface& hardware, const Scenario& s, double duration) {
  RunnerOptions options;
  options.duration = duration;
  options.realtime.lock_memory = false;
  Runner<AnyController> runner(hardware, s, lenient(s, hardware.encoders()), factory_for(s),
                               options);
  return runner.run();
}

/// Waits (bounded) until pred() holds.
bool eventually(const std::function<bool()>& pred, double seconds = 5.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return pred();
}

TEST(Runner, RunsThreeSecondsAtThreeKilohertzAndCountsEveryPeriod) {
  const Scenario s;
  SimActuator hardware(s, {});
  RunnerOptions options;
  options.duration = 3.0;
  Runner<AnyController> runner(hardware, s, lenient(s, hardware.encoders()), factory_for(s),
                               options);
  const RunReport r = runner.run();
  print_report(std::cout, r);

  EXPECT_EQ(r.expected_cycles, 9000u);
  EXPECT_EQ(r.cycles + r.skipped_periods, r.expected_cycles) << "every deadline run or skipped";
  EXPECT_GT(r.cycles, 0u);
  EXPECT_EQ(r.wakeup_latency.count, r.cycles);
  EXPECT_EQ(r.period_jitter.count, r.cycles - 1);
  EXPECT_EQ(r.cycle_time.count, r.cycles);
  EXPECT_EQ(r.update_time.count, r.active_cycles);
  EXPECT_GT(r.active_cycles, r.cycles / 2);
  EXPECT_EQ(r.supervisor.accepted, r.cycles) << "the sim backend delivers every period";
  EXPECT_EQ(r.trace_records + r.trace_dropped, r.cycles);
  EXPECT_EQ(r.trace_dropped, 0u) << "the ring holds more than the whole run";
  EXPECT_GE(r.wakeup_latency.max_us, r.wakeup_latency.p999_us);
  EXPECT_GE(r.wakeup_latency.p999_us, r.wakeup_latency.p99_us);
  EXPECT_GE(r.wakeup_latency.p99_us, r.wakeup_latency.p50_us);
  EXPECT_EQ(r.final_state, SupervisorState::kActive) << to_string(r.latched);
  EXPECT_FALSE(hardware.enabled()) << "the power stage is off after the run";
  EXPECT_EQ(r.hardware, "sim");
  EXPECT_EQ(r.controller, "ila");
}

/// The sim backend with one stall of `stall_s`, in the first read() at or after `stall_from_s`
/// from start(): the loop's next wake-up lands whole periods later.
class StallingActuator final : public ActuatorInterface {
 public:
  StallingActuator(const Scenario& s, double stall_from_s, double stall_s)
      : sim_(s, {}),
        stall_from_ns_(static_cast<std::int64_t>(stall_from_s * 1e9)),
        stall_ns_(static_cast<std::int64_t>(stall_s * 1e9)) {}

  [[nodiscard]] std::string_view name() const noexcept override { return sim_.name(); }
  [[nodiscard]] EncoderSpec encoders() const noexcept override { return sim_.encoders(); }
  void start() override {
    sim_.start();
    started_ns_ = monotonic_now_ns();
  }
  void stop() noexcept override { sim_.stop(); }
  ReadStatus read(SensorSample& out) noexcept override {
    const std::int64_t now = monotonic_now_ns();
    if (!stalled_ && now >= started_ns_ + stall_from_ns_) {
      stalled_ = true;
      sleep_until_ns(now + stall_ns_);
    }
    return sim_.read(out);
  }
  void write(const ActuatorCommand& command) noexcept override { sim_.write(command); }
  void enable() noexcept override { sim_.enable(); }
  void disable() noexcept override { sim_.disable(); }
  [[nodiscard]] bool enabled() const noexcept override { return sim_.enabled(); }

  [[nodiscard]] bool stalled() const noexcept { return stalled_; }

 private:
  SimActuator sim_;
  std::int64_t stall_from_ns_;
  std::int64_t stall_ns_;
  std::int64_t started_ns_ = 0;
  bool stalled_ = false;
};

TEST(Runner, AStallAcrossTheEndOfTheRunSkipsItsLastDeadlinesAndRunsNoCycleAfterIt) {
  // 600 deadlines in 0.2 s at 3 kHz; a 120-period stall starting within the last 60 periods
  // misses every remaining deadline. They are skipped, not run late past the end, and not
  // counted beyond the run (which once made cycles + skipped exceed the deadlines).
  const Scenario s;
  const double period = s.sim.control_period();
  StallingActuator hardware(s, 0.2 - 60 * period, 120 * period);
  const RunReport r = run_unlocked(hardware, s, 0.2);
  ASSERT_TRUE(hardware.stalled());
  EXPECT_EQ(r.expected_cycles, 600u);
  EXPECT_EQ(r.cycles + r.skipped_periods, r.expected_cycles);
  EXPECT_GE(r.skipped_periods, 1u) << "the stall missed the run's last deadline";
  EXPECT_EQ(r.supervisor.accepted, r.cycles);
}

TEST(Runner, TakesNewParametersAndRequestsWhileRunning) {
  const Scenario s;
  SimActuator hardware(s, {});
  RunnerOptions options;
  options.duration = 0.0;  // until stopped
  const auto trace = std::filesystem::temp_directory_path() / "seaforce_runner_trace.csv";
  options.trace_csv = trace.string();
  Runner<AnyController> runner(hardware, s, lenient(s, hardware.encoders()), factory_for(s),
                               options);
  RunReport report;
  std::thread thread([&] { report = runner.run(); });

  EXPECT_TRUE(eventually([&] { return runner.state() == SupervisorState::kActive; }));
  ControllerConfig retuned = s.controller;
  retuned.set_kind(ControllerKind::kIlar);
  retuned.parameters<IntegralSlidingModeController::Parameters>().switching_gain = 0.4;
  runner.set_controller_config(retuned);
  EXPECT_TRUE(eventually([&] { return runner.parameter_version() == 1; }));

  ControllerConfig invalid = s.controller;
  *find_number(invalid, "switching_gain") = -1.0;
  EXPECT_THROW(runner.set_controller_config(invalid), ConfigError);

  runner.request_disable();
  EXPECT_TRUE(eventually([&] { return runner.state() == SupervisorState::kDisabled; }));
  runner.request_enable();
  EXPECT_TRUE(eventually([&] { return runner.state() == SupervisorState::kActive; }));
  runner.request_clear();  // nothing to clear: rejected and counted
  const std::uint64_t before = runner.cycles();
  EXPECT_TRUE(eventually([&] { return runner.cycles() > before + 30; }));
  runner.request_stop();
  thread.join();

  EXPECT_EQ(report.parameter_updates, 1u);
  EXPECT_EQ(report.requests_rejected, 1u);
  EXPECT_EQ(report.expected_cycles, report.cycles + report.skipped_periods);
  // The trace holds every period; the version column switches from 0 to 1 once.
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line + "\n", trace_csv_header());
  std::uint64_t rows = 0;
  int switches = 0;
  char previous = '0';
  while (std::getline(in, line)) {
    ++rows;
    const char version = line.back();
    if (version != previous) ++switches;
    previous = version;
  }
  EXPECT_EQ(rows, report.trace_records);
  EXPECT_EQ(rows, report.cycles);
  EXPECT_EQ(switches, 1);
  EXPECT_EQ(previous, '1');
  std::filesystem::remove(trace);
}

TEST(Runner, PerPeriodWorkDoesNotAllocate) {
  // Setup allocates the same for any duration; the loop allocates nothing. A run three times
  // longer must allocate exactly as much.
  const Scenario s;
  auto allocations_for = [&](double duration) {
    SimActuator hardware(s, {});
    RunnerOptions options;
    options.duration = duration;
    options.realtime.lock_memory = false;
    Runner<AnyController> runner(hardware, s, lenient(s, hardware.encoders()), factory_for(s),
                                 options);
    seaforce::testing::AllocationCounter counter;
    const RunReport r = runner.run();
    EXPECT_GT(r.cycles, 0u);
    return counter.allocations();
  };
  const std::size_t short_run = allocations_for(0.2);
  const std::size_t long_run = allocations_for(0.6);
  EXPECT_EQ(short_run, long_run);
}

TEST(Runner, DrivesTheUdpBackendAgainstADriveSimulatorThread) {
  const Scenario s;
  const ProtocolKey key = ProtocolKey::generate();
  DriveSimulatorOptions d;
  d.bind = {"127.0.0.1", 0};
  d.key = key;
  d.watchdog_periods = 3000;      // a stalled VM must not trip the drive here (tested elsewhere)
  d.unsafe_long_timeouts = true;  // 1 s: beyond the safe bound, as a bench on a loaded VM
  DriveSimulator drive(s, d);
  std::atomic<bool> stop{false};
  std::thread drive_thread([&] {
    // As `seaforce drive-sim` does: real-time priority just below the controller's, so that a
    // busy machine does not starve the drive (a warning, not a failure, where refused).
    RealtimeStatus status;
    make_current_thread_realtime({.priority = 70, .cpu = -2, .lock_memory = false}, status);
    drive.run(10.0, stop);
  });

  UdpActuatorOptions u;
  u.drive = {"127.0.0.1", drive.port()};
  u.key = key;
  u.encoders = drive.encoders();
  UdpActuator hardware(u);
  RunnerOptions options;
  options.duration = 1.0;
  SupervisorConfig c = lenient(s, hardware.encoders());
  c.missing_limit = 100;  // the drive thread runs at normal priority on a shared machine
  c.repeat_limit = 100;
  c.max_sequence_gap = 300;
  Runner<AnyController> runner(hardware, s, c, factory_for(s), options);
  const RunReport r = runner.run();
  stop = true;
  drive_thread.join();
  print_report(std::cout, r);

  EXPECT_EQ(r.cycles + r.skipped_periods, 3000u);
  EXPECT_EQ(r.link.sent, 1 + r.cycles + 1 + 3)
      << "the handshake's confirmation, one per period, finish, three at stop";
  EXPECT_EQ(r.link.handshake_attempts, 1u);
  EXPECT_GT(r.link.accepted, r.cycles / 2);
  EXPECT_EQ(r.link.dropped_total(), 0u);
  EXPECT_GT(r.active_cycles, 0u);
  EXPECT_GT(drive.counters().steps_on_command, r.cycles / 2);
}

// Options that make no sense are refused, naming the field, instead of being clamped (a
// priority of 200 used to run at 99) or ignored (a CPU that does not exist used to run unpinned).
TEST(Runner, RefusesOptionsOutOfRangeInsteadOfClampingThem) {
  const Scenario s;
  SimActuator hardware(s, {});
  const auto refused = [&](const RunnerOptions& options, const std::string& field) {
    try {
      Runner<AnyController> runner(hardware, s, lenient(s, hardware.encoders()), factory_for(s),
                                   options);
      ADD_FAILURE() << field << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  RunnerOptions o;
  o.duration = -1.0;
  refused(o, "run.duration");
  o = {};
  o.duration = kNaN;
  refused(o, "run.duration");
  o = {};
  o.realtime.priority = 200;
  refused(o, "run.realtime.priority");
  o = {};
  o.realtime.priority = -1;
  refused(o, "run.realtime.priority");
  o = {};
  o.realtime.cpu = online_cpus();
  refused(o, "run.realtime.cpu");
  o = {};
  o.realtime.cpu = -3;
  refused(o, "run.realtime.cpu");
  o = {};
  o.trace_decimation = 0;
  refused(o, "run.trace_decimation");
  // The documented specials are accepted.
  o = {};
  o.realtime.priority = 0;
  o.realtime.cpu = -2;
  EXPECT_NO_THROW(
      Runner<AnyController>(hardware, s, lenient(s, hardware.encoders()), factory_for(s), o));
}

// A run reports what the safe reaction did and the controller configuration it ended with.
TEST(Runner, ReportsTheReactionAndTheFinalController) {
  const Scenario s;
  SimulatedDriveOptions d;
  d.faults.add({SampleFaultKind::kDrop, 600, 300, 0.0});
  SimActuator hardware(s, d);
  const RunReport r = run_unlocked(hardware, s, 0.5);
  EXPECT_EQ(r.final_state, SupervisorState::kFault);
  EXPECT_EQ(r.first_fault, SafetyFault::kSampleMissing);
  EXPECT_GT(r.fault_periods, 0u);
  // Every period in fault lacked fresh feedback or is within the damping time, capped.
  EXPECT_LE(r.fault_max_abs_torque, 0.3);
  EXPECT_LE(r.fault_torque_periods, 1500u);
  EXPECT_EQ(r.final_parameter_version, 0u);
  EXPECT_EQ(r.final_controller.kind(), s.controller.kind());
  EXPECT_DOUBLE_EQ(r.final_controller.nominal().spring_stiffness,
                   s.controller.nominal().spring_stiffness);
}

}  // namespace
}  // namespace seaforce::rt
