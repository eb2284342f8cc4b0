#include "seaforce/io/trace_writer.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include "trace_hdf5.hpp"

namespace seaforce::io {

std::string_view to_string(TraceFormat format) noexcept {
  return format == TraceFormat::kHdf5 ? "hdf5" : "csv";
}

std::optional<TraceFormat> parse_trace_format(std::string_view name) noexcept {
  for (const TraceFormat format : kTraceFormats) {
    if (name == to_string(format)) return format;
  }
  return std::nullopt;
}

std::string_view file_extension(TraceFormat format) noexcept {
  return format == TraceFormat::kHdf5 ? ".h5" : ".csv";
}

std::string trace_file_name(TraceFormat format) {
  return "trace" + std::string(file_extension(format));
}

void write_trace(const std::filesystem::path& file, const Trace& trace, TraceFormat format,
                 const TraceFileInfo& info) {
  if (format == TraceFormat::kHdf5) {
    detail::write_trace_hdf5(file, trace, info);
    return;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(errno));
  }
  write_trace_csv(out, trace, info);
  out.flush();
  if (!out) {
    throw std::runtime_error(file.string() + ": cannot write: " + std::strerror(errno));
  }
}

}  // namespace seaforce::io
