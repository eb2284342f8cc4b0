#pragma once
/// What a real-time run reports at its end (printed, and written as JSON by `seaforce run`).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/latency_histogram.hpp"
#include "seaforce/rt/realtime_thread.hpp"
#include "seaforce/rt/safety_fault.hpp"
#include "seaforce/rt/safety_supervisor.hpp"

namespace seaforce::rt {

/// How a run that was stopped before its duration ended (RunReport::stop).
struct StopRecord {
  std::string reason;  ///< "operator stop", "interrupted", ...; empty: the run ran its duration
  double seen_after_request = 0.0;          ///< request_stop() to the loop seeing it [s]
  double zero_torque_after_seen = 0.0;      ///< the loop seeing it to the zero command written [s]
  std::uint64_t periods_after_request = 0;  ///< control periods whose step began after it
};

struct RunReport {
  std::string hardware;             ///< backend name
  std::string controller;           ///< controller kind
  double control_rate = 0.0;        ///< [Hz]
  double requested_duration = 0.0;  ///< [s]
  double elapsed = 0.0;             ///< wall time of the loop [s]

  std::uint64_t cycles = 0;           ///< periods run
  std::uint64_t expected_cycles = 0;  ///< duration times rate
  std::uint64_t overruns = 0;         ///< periods whose work ran past the next deadline
  std::uint64_t skipped_periods = 0;  ///< whole periods missed and skipped

  LatencySummary wakeup_latency;  ///< wake-up minus deadline
  LatencySummary period_jitter;   ///< |actual period - nominal|
  LatencySummary update_time;     ///< controller update() execution
  LatencySummary cycle_time;      ///< read -> update -> write

  RealtimeStatus realtime;

  SupervisorState final_state = SupervisorState::kDisabled;
  FaultSet latched;
  std::optional<SafetyFault> first_fault;
  SupervisorCounters supervisor;
  LinkCounters link;

  std::uint64_t active_cycles = 0;
  double rms_error = 0.0;                ///< RMS of tau_s - tau_d while active [Nm]
  double max_abs_error = 0.0;            ///< [Nm]
  std::uint64_t stale_zero_periods = 0;  ///< active periods without a fresh sample (zero torque)

  // What the safe reaction did (docs/realtime.md states its worst case).
  std::uint64_t fault_periods = 0;         ///< periods in kFault
  std::uint64_t fault_torque_periods = 0;  ///< of those, with a non-zero torque command
  double fault_max_abs_torque = 0.0;       ///< [Nm]

  ControllerConfig final_controller;          ///< the configuration in use at the end
  std::uint64_t final_parameter_version = 0;  ///< its version (0: the initial one)

  std::uint64_t trace_records = 0;     ///< records taken by the logging thread
  std::uint64_t trace_dropped = 0;     ///< records lost to a full ring
  bool trace_write_failed = false;     ///< a record could not be written or kept
  std::uint64_t trace_write_lost = 0;  ///< records taken but not in the file (a write failed)
  std::string trace_write_error;       ///< why the trace is incomplete; empty when whole
  std::uint64_t parameter_updates = 0;
  std::uint64_t requests_rejected = 0;  ///< enable/disable/clear refused by the supervisor

  StopRecord stop;

  std::vector<std::string> warnings;
};

/// A short human-readable summary (a few lines and a latency table).
void print_report(std::ostream& out, const RunReport& report);

}  // namespace seaforce::rt
