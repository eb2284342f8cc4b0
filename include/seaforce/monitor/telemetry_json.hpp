#pragma once
/// The monitor's stream as JSON text: one `meta` message when a page connects (the columns with
/// their units from the trace's declaration, the fault and state names from their enums, the
/// limits to draw) and one `frame` per telemetry frame. Written by the monitor's hub thread, never
/// by the real-time loop or the logging thread.

#include <string>
#include <vector>

#include "seaforce/rt/telemetry_publisher.hpp"

namespace seaforce::monitor {

/// The trace columns the stream carries, by name (rt/trace_record.cpp declares them).
[[nodiscard]] const std::vector<std::string>& telemetry_column_names();

/// One gain the page may change: its dotted path (controller.*), current value and unit.
struct GainField {
  std::string path;
  std::string value;
  std::string unit;
};

/// What the page needs to draw and label the stream.
struct MonitorMeta {
  std::string scenario;
  std::string controller;
  std::string hardware;
  double control_rate = 0.0;    ///< [Hz]
  double telemetry_rate = 0.0;  ///< [Hz]
  double duration = 0.0;        ///< [s]; 0 = until stopped
  double torque_limit = 0.0;    ///< the supervisor's |tau_m| limit [Nm]
  std::vector<GainField> gains;
};

[[nodiscard]] std::string meta_json(const MonitorMeta& meta);
/// One frame; `sequence` numbers the frames the hub has made.
[[nodiscard]] std::string frame_json(const rt::TelemetryFrame& frame, std::uint64_t sequence);
/// The names of the faults in `bits` (FaultSet), in declaration order, as a JSON array.
[[nodiscard]] std::string fault_names_json(std::uint32_t bits);

}  // namespace seaforce::monitor
