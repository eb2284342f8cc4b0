// The CSV trace writer. Formatting dominates the cost of a long run's trace, so rows are built
// in a large buffer with std::to_chars (shortest round-trip form, no locale) and handed to the
// stream in big blocks.

#include <charconv>
#include <cmath>
#include <string>

#include "seaforce/io/trace_writer.hpp"

namespace seaforce::io {
namespace {

constexpr std::size_t kFlushAt = 1 << 20;  // bytes buffered before a write to the stream
constexpr std::size_t kMaxCell = 32;  // longest shortest-form double ("-2.2250738585072014e-308")

char* put_double(char* p, double value) {
  // to_chars would write a NaN's sign ("-nan"); a NaN is a NaN.
  if (std::isnan(value)) return std::char_traits<char>::copy(p, "nan", 3) + 3;
  return std::to_chars(p, p + kMaxCell, value).ptr;
}

void write_comments(std::ostream& out, const Trace& trace, const TraceFileInfo& info) {
  out << "# seaforce trace, format 1\n# units: ";
  const auto columns = Trace::columns();
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c == 0 ? "" : ",") << columns[c].unit;
  out << "\n# defined: ";
  for (std::size_t c = 0; c < columns.size(); ++c) {
    out << (c == 0 ? "" : ",") << (trace.is_defined(c) ? '1' : '0');
  }
  out << '\n';
  std::size_t begin = 0;
  while (begin < info.scenario.size()) {
    std::size_t end = info.scenario.find('\n', begin);
    if (end == std::string::npos) end = info.scenario.size();
    out << "# scenario: ";
    out.write(info.scenario.data() + begin, static_cast<std::streamsize>(end - begin));
    out << '\n';
    begin = end + 1;
  }
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c == 0 ? "" : ",") << columns[c].name;
  out << '\n';
}

}  // namespace

void write_trace_csv(std::ostream& out, const Trace& trace, const TraceFileInfo& info) {
  write_comments(out, trace, info);
  bool defined[Trace::kDoubleColumns];
  const double* columns[Trace::kDoubleColumns];
  for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
    defined[c] = trace.is_defined(c);
    columns[c] = trace.column(c).data();
  }
  const auto status = trace.status();
  std::string buffer(kFlushAt + Trace::kColumns * (kMaxCell + 1), '\0');
  char* const begin = buffer.data();
  char* p = begin;
  for (std::size_t row = 0; row < trace.size(); ++row) {
    for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
      if (defined[c]) p = put_double(p, columns[c][row]);
      *p++ = ',';
    }
    p = std::to_chars(p, p + kMaxCell, status[row]).ptr;
    *p++ = '\n';
    if (static_cast<std::size_t>(p - begin) >= kFlushAt) {
      out.write(begin, p - begin);
      p = begin;
    }
  }
  out.write(begin, p - begin);
}

}  // namespace seaforce::io
