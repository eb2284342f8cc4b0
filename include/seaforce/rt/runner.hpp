#pragma once
/// The real-time runner: a controller at control_rate against any ActuatorInterface.
///
///   real-time thread   SCHED_FIFO, pinned, memory locked (each when permitted, else a warning);
///                      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) to each deadline, then
///                      ControlCycle::step(): read -> supervise -> update -> supervise -> write.
///                      No allocation, lock, I/O or exception in the loop.
///   logging thread     drains an SPSC ring of TraceRecords, writes the CSV trace (--out) and
///                      feeds the live telemetry (options.telemetry), which the loop never sees
///                      but for a copy of the link counters every telemetry period.
///   any other thread   set_controller_config(): builds and configures the new controller off
///                      the real-time thread and publishes it through a triple buffer; the loop
///                      takes it at the next period boundary and resets it (the integral surface
///                      re-initialises, Eq. (20), so the hand-over has no reaching phase).
///                      request_enable/disable/clear/stop(): atomic flags, applied by the loop
///                      at the next period boundary.
///
///   Runner<AnyController> runner(hardware, scenario, supervisor_config,
///                                [dt](const ControllerConfig& c) { return make_controller(c, dt);
///                                }, options);
///   RunReport report = runner.run();   // blocks for options.duration
///
/// Safety limits (SupervisorConfig) are fixed for a run; only the controller can be retuned.

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/control_cycle.hpp"
#include "seaforce/rt/latency_histogram.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/realtime_thread.hpp"
#include "seaforce/rt/recorded_trace.hpp"
#include "seaforce/rt/run_report.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/spsc_ring.hpp"
#include "seaforce/rt/telemetry_publisher.hpp"
#include "seaforce/rt/trace_logger.hpp"
#include "seaforce/rt/triple_buffer.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::rt {

struct RunnerOptions {
  double duration = 3.0;  ///< [s], 0..1e7; 0 = until request_stop()
  RealtimeOptions realtime;
  std::size_t trace_capacity = 1u << 15;  ///< records the ring holds (~11 s at 3 kHz) [records]
  int trace_decimation = 1;               ///< trace every n-th period [periods]
  std::string trace_csv;                  ///< CSV trace file; empty = none
  bool keep_trace = false;                ///< keep the records for recorded_trace() (HDF5)
  bool auto_enable = true;                ///< request enable before the first period
  CommandMode mode = CommandMode::kTorque;
  TelemetryPublisher* telemetry = nullptr;  ///< live view (rt/telemetry_publisher.hpp); null: none

  /// The first value that makes no sense, naming "<prefix>.<field>": a negative or non-finite
  /// duration, a priority outside 0..max SCHED_FIFO priority, a CPU that is not online (-1 and
  /// -2 are the documented specials), a decimation below 1, an empty ring. Nothing is clamped.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "run") const {
    Validator v(prefix);
    v.in_range("duration", duration, 0.0, 1e7, "s")
        .in_range_int("realtime.priority", realtime.priority, 0, sched_get_priority_max(SCHED_FIFO))
        .in_range_int("realtime.cpu", realtime.cpu, -2, online_cpus() - 1)
        .in_range_int("trace_decimation", trace_decimation, 1, 1'000'000)
        .in_range_int("trace_capacity", static_cast<long long>(trace_capacity), 2, 1LL << 24);
    return v.error();
  }
};

template <RealtimeController C>
class Runner {
 public:
  using Factory = std::function<C(const ControllerConfig&)>;

  /// Validates everything and builds the first controller from scenario.controller (ConfigError).
  Runner(ActuatorInterface& hardware, const Scenario& scenario, const SupervisorConfig& supervisor,
         Factory factory, RunnerOptions options)
      : hardware_(hardware),
        scenario_(scenario),
        supervisor_(supervisor, scenario.sim.control_period()),
        factory_(std::move(factory)),
        options_(std::move(options)),
        controllers_(ControllerSlot<C>{scenario.controller, factory_(scenario.controller), 0}),
        ring_(options_.trace_capacity),
        cycle_(hardware, supervisor_, controllers_, scenario, options_.mode) {
    if (auto error = options_.validate()) throw ConfigError(*error);
  }

  /// Runs to the end (duration or request_stop()). Call once.
  RunReport run() {
    RunReport report;
    report.hardware = std::string(hardware_.name());
    report.controller = std::string(to_string(scenario_.controller.kind()));
    report.control_rate = scenario_.sim.control_rate;
    report.requested_duration = options_.duration;
    if (options_.keep_trace && options_.duration > 0) {
      // Room for the whole run up front, so that the logging thread does not copy columns midway.
      const double records =
          options_.duration * scenario_.sim.control_rate / options_.trace_decimation + 1;
      recorded_.reserve(static_cast<std::size_t>(std::min(records, 1e8)));
    }
    TraceLogger logger(ring_, options_.trace_csv, options_.keep_trace ? &recorded_ : nullptr,
                       options_.telemetry);
    hardware_.start();  // may throw, like the logger: nothing is locked yet
    logger.start();
    running_.store(true);
    std::thread loop([this] { realtime_loop(); });
    loop.join();
    running_.store(false);
    logger.finish();
    hardware_.stop();
    if (logger.write_failed()) {
      realtime_.warnings.push_back("writing the trace failed: " + logger.failure() + "; " +
                                   std::to_string(logger.records_lost()) + " of " +
                                   std::to_string(logger.records()) + " records lost");
    }
    report.realtime = realtime_;  // before unlocking, so that it says what the loop ran with
    unlock_process_memory(realtime_);

    report.elapsed = elapsed_s_;
    report.cycles = cycle_.counters().cycles;
    report.expected_cycles = expected_cycles_;
    report.overruns = overruns_;
    report.skipped_periods = skipped_;
    report.wakeup_latency = wakeup_.summary();
    report.period_jitter = jitter_.summary();
    report.update_time = update_.summary();
    report.cycle_time = cycle_time_.summary();
    report.warnings = report.realtime.warnings;
    report.final_state = final_state_;
    report.latched = final_latched_;
    report.first_fault = final_first_fault_;
    report.supervisor = supervisor_.counters();
    report.link = hardware_.link_counters();
    report.active_cycles = cycle_.counters().active_cycles;
    report.rms_error = report.active_cycles == 0
                           ? 0.0
                           : std::sqrt(cycle_.counters().sum_squared_error /
                                       static_cast<double>(report.active_cycles));
    report.max_abs_error = cycle_.counters().max_abs_error;
    report.stale_zero_periods = cycle_.counters().stale_zero_periods;
    report.fault_periods = cycle_.counters().fault_periods;
    report.fault_torque_periods = cycle_.counters().fault_torque_periods;
    report.fault_max_abs_torque = cycle_.counters().fault_max_abs_torque;
    report.final_controller = controllers_.front().config;  // the loop has ended: no race
    report.final_parameter_version = controllers_.front().version;
    report.trace_records = logger.records();
    report.trace_dropped = trace_dropped_;
    report.trace_write_failed = logger.write_failed();
    report.trace_write_lost = logger.records_lost();
    report.trace_write_error = logger.failure();
    report.parameter_updates = cycle_.counters().parameter_updates;
    report.requests_rejected = requests_rejected_;
    fill_stop(report);
    return report;
  }

  /// Builds the controller for `config` here (ConfigError when invalid; nothing is published)
  /// and hands it to the loop. One writer at a time; never blocks the loop. Returns the version
  /// the loop will report (TraceRecord::parameter_version) once it runs this controller.
  std::uint64_t set_controller_config(const ControllerConfig& config) {
    C controller = factory_(config);
    std::lock_guard<std::mutex> writer(writer_mutex_);
    ControllerSlot<C>& slot = controllers_.back();
    slot.config = config;
    slot.controller = std::move(controller);
    slot.version = ++published_version_;
    controllers_.publish();
    return slot.version;
  }

  /// Ends the run at the next period boundary (zero torque, then the stage off). `reason` is a
  /// string literal that the report keeps (RunReport::stop); the first request's reason counts.
  void request_stop(const char* reason = "stop requested") noexcept {
    const char* none = nullptr;
    if (stop_reason_.compare_exchange_strong(none, reason)) {
      stop_requested_ns_.store(monotonic_now_ns(), std::memory_order_relaxed);
    }
    stop_.store(true, std::memory_order_release);
  }
  void request_enable() noexcept { requests_.fetch_or(kEnable, std::memory_order_relaxed); }
  void request_disable() noexcept { requests_.fetch_or(kDisable, std::memory_order_relaxed); }
  void request_clear() noexcept { requests_.fetch_or(kClear, std::memory_order_relaxed); }

  // Live view for other threads (relaxed snapshots).
  [[nodiscard]] bool running() const noexcept { return running_.load(); }
  [[nodiscard]] std::uint64_t cycles() const noexcept { return live_cycles_.load(); }
  /// The records kept when options.keep_trace is set; read it after run() has returned.
  [[nodiscard]] const RecordedTrace& recorded_trace() const noexcept { return recorded_; }
  [[nodiscard]] SupervisorState state() const noexcept {
    return static_cast<SupervisorState>(live_state_.load());
  }
  [[nodiscard]] FaultSet latched() const noexcept { return FaultSet(live_latched_.load()); }
  [[nodiscard]] std::uint64_t parameter_version() const noexcept { return live_version_.load(); }

 private:
  static constexpr std::uint32_t kEnable = 1u << 0;
  static constexpr std::uint32_t kDisable = 1u << 1;
  static constexpr std::uint32_t kClear = 1u << 2;

  void apply_requests() noexcept {
    const std::uint32_t r = requests_.exchange(0, std::memory_order_relaxed);
    if (r == 0) return;
    // A clear and an enable together mean "clear, then enable again".
    if ((r & kClear) && !supervisor_.request_clear()) ++requests_rejected_;
    if ((r & kDisable) && !supervisor_.request_disable()) ++requests_rejected_;
    if ((r & kEnable) && !supervisor_.request_enable()) ++requests_rejected_;
  }

  void fill_stop(RunReport& report) const {
    const char* reason = stop_reason_.load();
    if (reason == nullptr || stop_seen_ns_ < 0) return;  // ended by its duration
    const std::int64_t requested = stop_requested_ns_.load();
    report.stop.reason = reason;
    report.stop.seen_after_request = static_cast<double>(stop_seen_ns_ - requested) * 1e-9;
    report.stop.zero_torque_after_seen =
        static_cast<double>(zero_torque_ns_ - stop_seen_ns_) * 1e-9;
    report.stop.periods_after_request = periods_after_stop_;
  }

  void realtime_loop() noexcept {
    try {
      // Locked here, once both threads exist: their stacks are locked with the rest, and a
      // lock limit too small for the process becomes a warning instead of a failed thread start.
      if (options_.realtime.lock_memory) lock_process_memory(realtime_);
      make_current_thread_realtime(options_.realtime, realtime_);
    } catch (...) {
      // Only warning text can fail to allocate here; the loop runs regardless.
    }
    const double period = scenario_.sim.control_period();
    const auto period_ns = static_cast<std::int64_t>(std::llround(period * 1e9));
    expected_cycles_ = options_.duration > 0.0
                           ? static_cast<std::uint64_t>(
                                 std::llround(options_.duration * scenario_.sim.control_rate))
                           : std::numeric_limits<std::uint64_t>::max();
    if (options_.auto_enable) supervisor_.request_enable();

    PeriodicTimer timer(period_ns);
    const std::int64_t start = monotonic_now_ns();
    timer.start(start + period_ns);
    std::int64_t previous_woke = -1;
    std::uint64_t consumed = 0;  // deadlines run or skipped
    int decimation = 0;
    const std::uint64_t link_every = link_publication_periods();
    while (consumed < expected_cycles_ && !stop_.load(std::memory_order_acquire)) {
      const Wakeup w = timer.wait();
      // A stop that came in while the loop slept is obeyed now, not after one more period.
      if (stop_.load(std::memory_order_acquire)) break;
      if (w.overrun) ++overruns_;
      if (w.skipped >= expected_cycles_ - consumed) {
        // A stall across the run's end: its remaining deadlines were all missed, and a cycle
        // now would run after the requested duration. Count them as skipped and stop, so that
        // cycles + skipped periods is the run's deadlines exactly.
        skipped_ += expected_cycles_ - consumed;
        consumed = expected_cycles_;
        break;
      }
      consumed += 1 + w.skipped;
      skipped_ += w.skipped;
      apply_requests();

      const std::int64_t begin = monotonic_now_ns();
      const TraceRecord record = cycle_.step({w.lateness_ns, w.overrun});
      const std::int64_t end = monotonic_now_ns();
      const std::int64_t stop_at = stop_requested_ns_.load(std::memory_order_relaxed);
      if (stop_at != 0 && begin > stop_at) ++periods_after_stop_;

      wakeup_.record(w.lateness_ns);
      if (previous_woke >= 0) {
        const std::int64_t expected = static_cast<std::int64_t>(1 + w.skipped) * period_ns;
        const std::int64_t deviation = w.woke_ns - previous_woke - expected;
        jitter_.record(deviation < 0 ? -deviation : deviation);
      }
      previous_woke = w.woke_ns;
      cycle_time_.record(end - begin);
      if (record.update_ns >= 0) update_.record(record.update_ns);
      if (++decimation >= options_.trace_decimation) {
        decimation = 0;
        if (!ring_.try_push(record)) ++trace_dropped_;
      }
      live_cycles_.store(record.cycle + 1, std::memory_order_relaxed);
      live_state_.store(record.state, std::memory_order_relaxed);
      live_latched_.store(record.latched, std::memory_order_relaxed);
      live_version_.store(record.parameter_version, std::memory_order_relaxed);
      if (options_.telemetry != nullptr && record.cycle % link_every == 0) {
        options_.telemetry->publish_link(hardware_.link_counters());
      }
    }
    if (stop_.load(std::memory_order_acquire)) stop_seen_ns_ = monotonic_now_ns();
    final_state_ = supervisor_.state();
    final_latched_ = supervisor_.latched();
    final_first_fault_ = supervisor_.first_fault();
    cycle_.finish();
    if (stop_seen_ns_ >= 0) zero_torque_ns_ = monotonic_now_ns();
    elapsed_s_ = static_cast<double>(monotonic_now_ns() - start) * 1e-9;
    if (options_.duration > 0.0 && consumed < expected_cycles_) expected_cycles_ = consumed;
    if (options_.duration == 0.0) expected_cycles_ = consumed;
  }

  /// The loop copies the link counters for the telemetry once per telemetry frame.
  [[nodiscard]] std::uint64_t link_publication_periods() const noexcept {
    if (options_.telemetry == nullptr) return 1;
    const double periods = scenario_.sim.control_rate / options_.telemetry->options().rate;
    return periods < 1.0 ? 1 : static_cast<std::uint64_t>(periods);
  }

  ActuatorInterface& hardware_;
  Scenario scenario_;
  SafetySupervisor supervisor_;
  Factory factory_;
  RunnerOptions options_;
  TripleBuffer<ControllerSlot<C>> controllers_;
  SpscRing<TraceRecord> ring_;
  RecordedTrace recorded_;
  ControlCycle<C> cycle_;

  std::mutex writer_mutex_;  // serialises writers only; the loop never takes it
  std::uint64_t published_version_ = 0;

  std::atomic<bool> stop_{false};
  std::atomic<const char*> stop_reason_{nullptr};
  std::atomic<std::int64_t> stop_requested_ns_{0};
  std::atomic<std::uint32_t> requests_{0};
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> live_cycles_{0};
  std::atomic<std::uint8_t> live_state_{0};
  std::atomic<std::uint32_t> live_latched_{0};
  std::atomic<std::uint64_t> live_version_{0};

  // Written by the loop thread, read after it is joined.
  RealtimeStatus realtime_;
  LatencyHistogram wakeup_;
  LatencyHistogram jitter_;
  LatencyHistogram update_;
  LatencyHistogram cycle_time_;
  std::uint64_t expected_cycles_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t skipped_ = 0;
  std::uint64_t trace_dropped_ = 0;
  std::uint64_t requests_rejected_ = 0;
  double elapsed_s_ = 0.0;
  std::int64_t stop_seen_ns_ = -1;        // when the loop saw the stop request [ns, monotonic]
  std::int64_t zero_torque_ns_ = -1;      // when the zero-torque command had been written
  std::uint64_t periods_after_stop_ = 0;  // periods whose step began after the request
  SupervisorState final_state_ = SupervisorState::kDisabled;
  FaultSet final_latched_;
  std::optional<SafetyFault> final_first_fault_;
};

}  // namespace seaforce::rt
