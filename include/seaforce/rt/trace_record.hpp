#pragma once
/// One period of the real-time loop as it goes to the logging thread (through SpscRing) and to
/// the CSV trace: plain, trivially copyable, fixed size.

#include <cstdint>
#include <cstdio>
#include <span>

#include "seaforce/sim/trace.hpp"

namespace seaforce::rt {

struct TraceRecord {
  std::uint64_t cycle = 0;
  double time = 0.0;             ///< since the start of the run [s]
  std::int64_t lateness_ns = 0;  ///< wake-up minus deadline [ns]
  std::int64_t update_ns = -1;   ///< controller update() time [ns]; -1 when it did not run
  double tau_d = 0.0;            ///< reference [Nm]
  double tau_s = 0.0;            ///< measured spring torque k_nominal (theta_m - theta_h) [Nm]
  double theta_m = 0.0;          ///< [rad]
  double theta_h = 0.0;          ///< [rad]
  double omega_m = 0.0;          ///< [rad/s]
  double omega_h = 0.0;          ///< [rad/s]
  double alpha_h = 0.0;          ///< [rad/s^2]
  double tau_command = 0.0;      ///< torque sent to the drive [Nm]
  double w = 0.0;                ///< the controller's sliding variable [Nm/s] (NaN if none)
  std::uint32_t conditions = 0;  ///< FaultSet bits failing this period
  std::uint32_t latched = 0;     ///< FaultSet bits latched
  std::uint16_t controller_status = 0;  ///< StatusFlag bits
  std::uint8_t state = 0;               ///< SupervisorState
  std::uint8_t fresh = 0;               ///< 1 when this period's sample was accepted
  std::uint64_t parameter_version = 0;  ///< which published controller ran
};

/// The columns of the trace, in TraceRecord's order, with their units: the CSV header and the
/// HDF5 datasets (rt/recorded_trace.hpp) are named from this table.
[[nodiscard]] std::span<const TraceColumn> trace_columns() noexcept;
/// The CSV header line (with newline) matching write_csv_row(): the names of trace_columns().
[[nodiscard]] const char* trace_csv_header() noexcept;
/// Writes one record as a CSV line, each double in the shortest text that reads back to the same
/// value (std::to_chars; NaN as "nan"); false on an I/O error. For the logging thread only.
bool write_csv_row(std::FILE* file, const TraceRecord& record) noexcept;

}  // namespace seaforce::rt
