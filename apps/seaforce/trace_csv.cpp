#include "trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

namespace seaforce::cli {

void write_trace_csv(std::ostream& out, const Trace& trace) {
  const auto names = Trace::column_names();
  for (std::size_t c = 0; c < names.size(); ++c) out << (c == 0 ? "" : ",") << names[c];
  out << '\n';
  std::string line;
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
    out << line;
  }
}

void write_trace_csv(const std::filesystem::path& file, const Trace& trace) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the trace");
  write_trace_csv(out, trace);
  out.flush();
  if (!out) throw std::runtime_error(file.string() + ": error while writing the trace");
}

}  // namespace seaforce::cli
