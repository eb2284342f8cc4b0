// The live telemetry made on the logging thread: decimated to its rate in run time, with every
// change of the supervisor's state kept, values equal to the trace's, and a viewer that stops
// reading costs the logging thread nothing (no wait, no allocation) and the trace nothing.

#include "seaforce/rt/telemetry_publisher.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/rt/runner.hpp"
#include "seaforce/rt/sim_actuator.hpp"
#include "seaforce/rt/trace_logger.hpp"
#include "seaforce/rt/trace_values.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce::rt {
namespace {

constexpr double kRate = 3000.0;  // the loop's rate in these records [Hz]

TraceRecord record_at(std::uint64_t cycle) {
  TraceRecord r;
  r.cycle = cycle;
  r.time = static_cast<double>(cycle) / kRate;
  r.lateness_ns = static_cast<std::int64_t>(1000 + cycle % 97);
  r.tau_d = 0.001 * static_cast<double>(cycle);
  r.tau_s = -0.5 * r.tau_d;
  r.tau_command = 0.25;
  r.state = static_cast<std::uint8_t>(SupervisorState::kActive);
  return r;
}

std::vector<TelemetryFrame> drain(TelemetryPublisher& t) {
  std::vector<TelemetryFrame> frames;
  while (auto f = t.try_pop()) frames.push_back(*f);
  return frames;
}

TEST(TelemetryPublisher, KeepsOneFramePerStreamPeriodWithTheRecordsValues) {
  TelemetryPublisher telemetry({.rate = 200.0, .capacity = 1024});
  for (std::uint64_t i = 0; i < 3000; ++i) telemetry.offer(record_at(i));  // 1 s of records
  const auto frames = drain(telemetry);
  ASSERT_EQ(frames.size(), 200u) << "one frame every 5 ms of run time";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const TraceRecord& r = frames[k].record;
    EXPECT_EQ(r.cycle, 15 * k) << "3000 Hz / 200 Hz: every 15th record";
    EXPECT_EQ(r.tau_d, record_at(r.cycle).tau_d);
    EXPECT_EQ(r.tau_s, record_at(r.cycle).tau_s);
    EXPECT_FALSE(frames[k].change);
    EXPECT_EQ(frames[k].records_seen, r.cycle + 1);
  }
  EXPECT_GT(frames.back().wakeup.count, 2985u - 301u) << "percentiles at most 0.1 s old";
  EXPECT_NEAR(frames.back().wakeup.p99_us, 1.096, 0.02);
  EXPECT_EQ(telemetry.dropped(), 0u);
}

TEST(TelemetryPublisher, NeverDecimatesAwayAChangeOfStateOrFaults) {
  TelemetryPublisher telemetry({.rate = 200.0, .capacity = 1024});
  for (std::uint64_t i = 0; i < 300; ++i) {
    TraceRecord r = record_at(i);
    if (i >= 101) {  // between two regular frames (90 and 105)
      r.state = static_cast<std::uint8_t>(SupervisorState::kFault);
      r.latched = FaultSet::bit(SafetyFault::kDriveFault);
    }
    telemetry.offer(r);
  }
  const auto frames = drain(telemetry);
  std::vector<std::uint64_t> changes;
  for (const TelemetryFrame& f : frames) {
    if (f.change) changes.push_back(f.record.cycle);
  }
  ASSERT_EQ(changes, std::vector<std::uint64_t>{101});
  EXPECT_EQ(frames.size(), 21u) << "the 20 regular frames and the change";
}

TEST(TelemetryPublisher, AViewerThatStopsReadingNeitherBlocksNorAllocates) {
  TelemetryPublisher telemetry({.rate = 10000.0, .capacity = 16});
  testing::AllocationCounter counter;
  for (std::uint64_t i = 0; i < 100000; ++i) telemetry.offer(record_at(i));
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(telemetry.frames(), 100000u);
  EXPECT_EQ(telemetry.dropped(), 100000u - 16u) << "the ring holds 16; the rest is dropped";
  const auto frames = drain(telemetry);
  ASSERT_EQ(frames.size(), 16u);
  EXPECT_EQ(frames.front().record.cycle, 0u) << "the oldest frames stay, in order";
  telemetry.offer(record_at(100000));
  EXPECT_EQ(drain(telemetry).front().frames_dropped, 100000u - 16u) << "the gap is reported";
}

TEST(TelemetryPublisher, RefusesARateOutOfRangeNamingTheField) {
  try {
    TelemetryPublisher telemetry({.rate = 0.0});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("telemetry.rate"), std::string::npos) << e.what();
  }
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The CSV the logging thread writes for `records`, with or without a telemetry nobody reads.
std::string logged_csv(std::uint64_t records, TelemetryPublisher* telemetry,
                       const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  SpscRing<TraceRecord> ring(1u << 16);
  for (std::uint64_t i = 0; i < records; ++i) ring.try_push(record_at(i));
  TraceLogger logger(ring, path.string(), nullptr, telemetry);
  logger.start();
  logger.finish();
  EXPECT_EQ(logger.records(), records);
  EXPECT_FALSE(logger.write_failed());
  std::string text = read_file(path);
  std::filesystem::remove(path);
  return text;
}

TEST(TelemetryPublisher, AStalledViewerLeavesTheTraceAsWithout) {
  TelemetryPublisher stalled({.rate = 200.0, .capacity = 4});
  const std::string with = logged_csv(30000, &stalled, "seaforce_telemetry_with.csv");
  const std::string without = logged_csv(30000, nullptr, "seaforce_telemetry_without.csv");
  EXPECT_EQ(with, without);
  EXPECT_EQ(stalled.frames(), 2000u);
  EXPECT_EQ(stalled.dropped(), 1996u);
}

TEST(TelemetryPublisher, TheRunnerFeedsItFromTheLoggerAndTheLoopPublishesLinkCounters) {
  Scenario s;
  s.sim.control_rate = 1000.0;
  SimActuator hardware(s, {});
  SupervisorConfig supervisor = supervisor_config_for(s, hardware.encoders());
  supervisor.watchdog_timeout = 1.0;  // a shared VM stalls now and then
  supervisor.overrun_limit = 1'000'000;
  TelemetryPublisher stalled({.rate = 100.0, .capacity = 4});  // nobody reads it
  RunnerOptions options;
  options.duration = 0.5;
  options.realtime.lock_memory = false;
  options.telemetry = &stalled;
  const double dt = s.sim.control_period();
  Runner<AnyController> runner(
      hardware, s, supervisor, [dt](const ControllerConfig& c) { return make_controller(c, dt); },
      options);
  const RunReport r = runner.run();
  EXPECT_EQ(r.trace_dropped, 0u);
  EXPECT_EQ(r.trace_records, r.cycles);
  EXPECT_GE(stalled.frames(), 40u);
  EXPECT_EQ(stalled.dropped(), stalled.frames() - 4);
  const auto frames = drain(stalled);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_GT(frames.back().link_updates, 0u) << "the loop copied the link counters";
}

TEST(RunnerStop, AStopRequestedWhileTheLoopSleepsRunsNoFurtherPeriodAndKeepsItsReason) {
  Scenario s;
  SimActuator hardware(s, {});
  SupervisorConfig supervisor = supervisor_config_for(s, hardware.encoders());
  supervisor.watchdog_timeout = 1.0;
  supervisor.overrun_limit = 1'000'000;
  RunnerOptions options;
  options.duration = 30.0;
  options.realtime.lock_memory = false;
  const double dt = s.sim.control_period();
  Runner<AnyController> runner(
      hardware, s, supervisor, [dt](const ControllerConfig& c) { return make_controller(c, dt); },
      options);
  std::thread stopper([&] {
    while (runner.cycles() < 300) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    runner.request_stop("operator stop");
    runner.request_stop("interrupted");  // the first reason counts
  });
  const RunReport r = runner.run();
  stopper.join();
  EXPECT_EQ(r.stop.reason, "operator stop");
  EXPECT_EQ(r.stop.periods_after_request, 0u)
      << "the loop checks for a stop when it wakes, before it runs the period";
  EXPECT_GE(r.stop.seen_after_request, 0.0);
  EXPECT_GE(r.stop.zero_torque_after_seen, 0.0);
  EXPECT_FALSE(hardware.enabled());
  EXPECT_LT(r.cycles, 30000u);
}

TEST(TraceValues, FollowTheColumnsOfTheCsvTrace) {
  TraceRecord r = record_at(7);
  r.update_ns = 321;
  r.theta_m = 0.125;
  r.theta_h = -0.25;
  r.omega_m = 3.5;
  r.omega_h = -1.5;
  r.alpha_h = 9.0;
  r.w = -2.0;
  r.conditions = 5;
  r.latched = 4;
  r.controller_status = 3;
  r.fresh = 1;
  r.parameter_version = 2;
  const auto path = std::filesystem::temp_directory_path() / "seaforce_trace_values.csv";
  std::FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr);
  ASSERT_TRUE(write_csv_row(file, r));
  std::fclose(file);
  std::stringstream row(read_file(path));
  std::filesystem::remove(path);
  const auto columns = trace_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    std::string cell;
    std::getline(row, cell, i + 1 < columns.size() ? ',' : '\n');
    EXPECT_EQ(trace_value(r, i), std::stod(cell)) << columns[i].name;
    EXPECT_EQ(trace_column_index(columns[i].name), i);
  }
  EXPECT_FALSE(trace_column_index("tau_x"));
}

}  // namespace
}  // namespace seaforce::rt
