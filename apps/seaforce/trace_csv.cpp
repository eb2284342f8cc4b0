#include "trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "output_directory.hpp"

namespace seaforce::cli {

namespace {

// The header line, then one line per row into `line`, handed to `emit` a line at a time.
template <class Emit>
void format_trace_csv(const Trace& trace, Emit emit) {
  const auto names = Trace::column_names();
  std::string line;
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c > 0) line += ',';
    line += names[c];
  }
  line += '\n';
  emit(line);
  char buffer[64];
  for (std::size_t row = 0; row < trace.size(); ++row) {
    line.clear();
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c > 0) line += ',';
      if (!trace.is_defined(c)) continue;  // not applicable to this controller: empty cell
      const double value = trace.value(c, row);
      if (std::isnan(value)) {
        line += "nan";  // without to_chars' sign of the NaN
        continue;
      }
      const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
      line.append(buffer, result.ptr);
    }
    line += '\n';
    emit(line);
  }
}

}  // namespace

void write_trace_csv(std::ostream& out, const Trace& trace) {
  format_trace_csv(trace, [&out](const std::string& line) { out << line; });
}

void write_trace_csv(const std::filesystem::path& file, const Trace& trace) {
  OutputFile out(file);
  format_trace_csv(trace, [&out](const std::string& line) { out.write(line); });
  out.close();
}

}  // namespace seaforce::cli
