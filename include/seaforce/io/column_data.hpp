#pragma once
/// A trace as a list of named columns of equal length, the form the HDF5 writer takes: the
/// simulator's Trace and the real-time runner's records (rt/recorded_trace.hpp) both become one,
/// so the file layout (docs/traces.md) is decided in one place. Views only: the caller keeps the
/// values alive while the file is written.

#include <cstdint>
#include <filesystem>
#include <span>
#include <variant>

#include "seaforce/io/trace_writer.hpp"
#include "seaforce/sim/trace.hpp"

namespace seaforce::io {

/// The values of one column, in the type they are stored as.
using ColumnValues = std::variant<std::span<const double>, std::span<const std::int64_t>,
                                  std::span<const std::uint64_t>, std::span<const std::uint32_t>,
                                  std::span<const std::uint16_t>, std::span<const std::uint8_t>>;

struct ColumnData {
  TraceColumn column;   ///< name, unit, description
  bool defined = true;  ///< false: the values are NaN placeholders (attribute defined = 0)
  ColumnValues values;
};

/// Writes `file` (replacing it) as an HDF5 trace of `columns`, in their order. Throws
/// std::runtime_error naming the file when the columns differ in length or the file cannot be
/// written completely. One thread at a time (see write_trace()).
void write_columns_hdf5(const std::filesystem::path& file, std::span<const ColumnData> columns,
                        const TraceFileInfo& info = {});

}  // namespace seaforce::io
