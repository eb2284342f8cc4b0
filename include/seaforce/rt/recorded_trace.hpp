#pragma once
/// The real-time trace kept in memory, one growing vector per column, for a file written after the
/// run (HDF5: io::write_columns_hdf5). Only the logging thread appends to it, so the control
/// thread never allocates for it; it is read once the logger has finished.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "seaforce/io/column_data.hpp"
#include "seaforce/rt/trace_record.hpp"

namespace seaforce::rt {

class RecordedTrace {
 public:
  /// Room for `records` without reallocating (a hint: appending beyond it still works).
  void reserve(std::size_t records);
  /// Throws std::bad_alloc when memory runs out (the caller marks the trace incomplete).
  void append(const TraceRecord& record);
  [[nodiscard]] std::size_t size() const noexcept { return cycle_.size(); }

  /// Views of the columns in trace_columns() order, all defined; valid while this lives and is not
  /// appended to.
  [[nodiscard]] std::vector<io::ColumnData> columns() const;

 private:
  std::vector<std::uint64_t> cycle_;
  std::vector<double> time_;
  std::vector<std::int64_t> lateness_ns_;
  std::vector<std::int64_t> update_ns_;
  std::vector<double> tau_d_, tau_s_, theta_m_, theta_h_, omega_m_, omega_h_, alpha_h_,
      tau_command_, w_;
  std::vector<std::uint32_t> conditions_, latched_;
  std::vector<std::uint16_t> controller_status_;
  std::vector<std::uint8_t> state_, fresh_;
  std::vector<std::uint64_t> parameter_version_;
};

}  // namespace seaforce::rt
