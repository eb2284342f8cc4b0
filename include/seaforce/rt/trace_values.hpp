#pragma once
/// A TraceRecord's fields by column, in the order and with the names of trace_columns(): what
/// the live telemetry (rt/telemetry_publisher.hpp) and the monitor page take from the same
/// declaration as the CSV and HDF5 traces.

#include <cstddef>
#include <optional>
#include <string_view>

#include "seaforce/rt/trace_record.hpp"

namespace seaforce::rt {

/// The value of column `index` of trace_columns() as a double (counters and bit sets converted;
/// exact below 2^53). NaN for an index past the last column.
[[nodiscard]] double trace_value(const TraceRecord& record, std::size_t index) noexcept;

/// The index of the column called `name` in trace_columns(), if there is one.
[[nodiscard]] std::optional<std::size_t> trace_column_index(std::string_view name) noexcept;

}  // namespace seaforce::rt
