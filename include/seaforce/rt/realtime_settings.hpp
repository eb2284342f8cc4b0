#pragma once
/// The settings of the real-time commands beside the supervisor's (SupervisorConfig), each
/// declared once in its visit() (core/field_spec.hpp). They are the sections of the scenario
/// file's `realtime:` map, and each field with a flag is also a command-line override:
///
///   realtime:
///     link: {counter_bits: 16}        # both ends of the drive protocol: run and drive-sim
///     runner: {priority: 70}          # seaforce run
///     supervisor: {missing_limit: 5}  # seaforce run (SupervisorConfig)
///     drive_sim: {watchdog_periods: 60}  # seaforce drive-sim

#include <cstdint>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/rt/drive_protocol.hpp"

namespace seaforce::rt {

[[nodiscard]] std::string_view to_string(CommandMode mode) noexcept;
[[nodiscard]] bool parse_setting(std::string_view name, CommandMode& out) noexcept;
[[nodiscard]] constexpr std::string_view setting_choices(CommandMode) noexcept {
  return "torque, current";
}

/// The thread's scheduling, declared alike for the runner and the drive (defaults differ).
template <class V>
void visit_scheduling(V& v, int& priority, int& cpu) {
  v.field("priority", priority,
          {.range = closed(0, 99),
           .doc = "SCHED_FIFO priority, 0 = normal scheduling",
           .flag = "priority"});
  v.field("cpu", cpu,
          {.range = closed(-2, 4095),
           .doc = "online CPU to pin the thread to; -1 = the last CPU; -2 = no pinning",
           .flag = "cpu"});
}

/// How the drive's counters are read: both ends must agree.
struct LinkSettings {
  int counter_bits = 32;             ///< [bits]
  std::uint32_t counter_offset = 0;  ///< [counts]
  int sequence_bits = 32;            ///< [bits]

  template <class V>
  void visit(V& v) {
    v.field("counter_bits", counter_bits,
            {.unit = "bits",
             .range = closed(8, 32),
             .doc = "encoder counter width (both ends the same)",
             .flag = "counter-bits"});
    v.field("counter_offset", counter_offset,
            {.unit = "counts",
             .range = closed(0, 4294967295.0),
             .doc = "raw count of the zero angle (sim: where counting starts)",
             .flag = "counter-offset"});
    v.field("sequence_bits", sequence_bits,
            {.unit = "bits",
             .range = closed(8, 32),
             .doc = "width of the drive's sample counter",
             .flag = "sequence-bits"});
  }
};

/// The loop of `seaforce run` (RunnerOptions, RealtimeOptions).
struct RunnerSettings {
  int priority = 80;
  int cpu = -1;
  bool lock_memory = true;
  int trace_every = 1;
  bool enable = true;
  CommandMode mode = CommandMode::kTorque;

  template <class V>
  void visit(V& v) {
    visit_scheduling(v, priority, cpu);
    v.field("lock_memory", lock_memory,
            {.doc = "lock the process's memory (mlockall)", .flag = "no-mlock"});
    v.field("trace_every", trace_every,
            {.unit = "periods",
             .range = closed(1, 1e6),
             .doc = "trace every n-th period",
             .flag = "trace-every"});
    v.field("enable", enable,
            {.doc = "request enable before the first period (else: --commands enable)",
             .flag = "no-enable"});
    v.field("mode", mode, {.doc = "command mode: torque [Nm] or current [A]", .flag = "mode"});
  }
};

/// The drive side of `seaforce drive-sim` (DriveSimulatorOptions).
struct DriveSimSettings {
  std::uint32_t sequence_offset = 0;
  int watchdog_periods = 30;
  int max_feedback_lag = 30;
  bool unsafe_long_timeouts = false;
  int priority = 79;
  int cpu = -2;

  template <class V>
  void visit(V& v) {
    v.field("sequence_offset", sequence_offset,
            {.range = closed(0, 4294967295.0),
             .doc = "the first sample's sequence number",
             .flag = "sequence-offset"});
    v.field("watchdog_periods", watchdog_periods,
            {.unit = "periods",
             .range = closed(1, 1e6),
             .doc = "periods without a command before torque off; at most 0.1 s of periods "
                    "(300 at 3 kHz) unless unsafe_long_timeouts",
             .flag = "watchdog-periods"});
    v.field("max_feedback_lag", max_feedback_lag,
            {.unit = "datagrams",
             .range = closed(1, 1e6),
             .doc = "largest lag of a command's feedback acknowledgement before torque off; at "
                    "most 0.1 s of periods unless unsafe_long_timeouts",
             .flag = "max-feedback-lag"});
    v.field("unsafe_long_timeouts", unsafe_long_timeouts,
            {.doc = "allow the two timeouts above up to 1000000 periods (a bench only: the drive "
                    "may then hold a command that long; printed as a warning and in --json)",
             .flag = "unsafe-long-timeouts"});
    visit_scheduling(v, priority, cpu);
  }
};

}  // namespace seaforce::rt
