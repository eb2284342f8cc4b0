#pragma once
/// A simulation Trace written to a file made for it: CSV (text, exact, for spreadsheets and quick
/// looks) or HDF5 (binary, one chunked and compressed dataset per column, for h5py, pandas and
/// MATLAB). Both carry every column with its unit (Trace::columns()) and, when given, the
/// effective scenario; docs/traces.md describes the two layouts.
///
///   io::TraceFileInfo info{to_yaml(scenario)};
///   io::write_trace(dir / io::trace_file_name(format), trace, format, info);
///
/// In both formats a column the trace marks undefined (Trace::is_defined) is kept, empty: empty
/// cells in CSV, a dataset of NaN with the attribute defined = 0 in HDF5. A non-finite value in a
/// defined column is written as such (`nan`, `inf`, `-inf` in CSV), never as an empty cell.
/// Numbers are exact in both: CSV uses the shortest text that reads back to the same double.

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "seaforce/sim/trace.hpp"

namespace seaforce::io {

enum class TraceFormat { kCsv, kHdf5 };
inline constexpr std::array<TraceFormat, 2> kTraceFormats = {TraceFormat::kCsv, TraceFormat::kHdf5};

/// "csv" or "hdf5", as the command line spells them.
[[nodiscard]] std::string_view to_string(TraceFormat format) noexcept;
/// The format spelled `name` ("csv", "hdf5"); nullopt for anything else.
[[nodiscard]] std::optional<TraceFormat> parse_trace_format(std::string_view name) noexcept;
/// ".csv" or ".h5".
[[nodiscard]] std::string_view file_extension(TraceFormat format) noexcept;
/// "trace.csv" or "trace.h5": the name a command gives its trace.
[[nodiscard]] std::string trace_file_name(TraceFormat format);

/// What a trace file records besides the columns.
struct TraceFileInfo {
  std::string scenario;  ///< the effective scenario (YAML text); empty: none recorded
};

/// The CSV layout: `#` comment lines (format, units, which columns are defined, scenario), the
/// header of column names, then one row per control period.
void write_trace_csv(std::ostream& out, const Trace& trace, const TraceFileInfo& info = {});

/// Writes `file` (replacing it) in `format`. Throws std::runtime_error naming the file when it
/// cannot be written completely. HDF5 files are written by one thread at a time (Debian's HDF5
/// is built without thread safety): call it for kHdf5 from one thread only, as the CLI does.
void write_trace(const std::filesystem::path& file, const Trace& trace, TraceFormat format,
                 const TraceFileInfo& info = {});

}  // namespace seaforce::io
