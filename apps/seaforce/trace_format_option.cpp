#include "trace_format_option.hpp"

#include <string>
#include <vector>

namespace seaforce::cli {

void add_trace_format_option(CLI::App& command, io::TraceFormat& format) {
  std::vector<std::string> names;
  for (const io::TraceFormat f : io::kTraceFormats) names.emplace_back(io::to_string(f));
  command
      .add_option_function<std::string>(
          "--trace-format",
          [&format](const std::string& name) { format = *io::parse_trace_format(name); },
          "File format of the traces: csv (text) or hdf5 (one dataset per column); "
          "docs/traces.md")
      ->check(CLI::IsMember(names))
      ->default_str(std::string(io::to_string(format)));
}

}  // namespace seaforce::cli
