#include "seaforce/identification/logged_run.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "seaforce/config/config_file.hpp"

namespace seaforce {

namespace {

constexpr std::array<std::string_view, 2> kTimeSources = {"t", "time"};
constexpr std::array<std::string_view, 2> kCommandSources = {"tau_m", "tau_command"};
constexpr std::array<std::string_view, 1> kThetaMSources = {"theta_m"};
constexpr std::array<std::string_view, 1> kThetaHSources = {"theta_h"};
constexpr std::array<std::string_view, 1> kReferenceSources = {"tau_d"};

constexpr std::array<LoggedColumn, 5> kColumns = {{
    {"t", kTimeSources, true},
    {"tau_m", kCommandSources, true},
    {"theta_m", kThetaMSources, true},
    {"theta_h", kThetaHSources, true},
    {"tau_d", kReferenceSources, false},
}};

// Run is LoggedRun or const LoggedRun.
template <typename Run>
auto& member(Run& run, std::size_t quantity) {
  const std::array members = {&run.t, &run.tau_m, &run.theta_m, &run.theta_h, &run.tau_d};
  static_assert(members.size() == kColumns.size());
  return *members[quantity];
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::optional<double> parse_cell(std::string_view cell) {
  while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.remove_suffix(1);
  while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

// The lines of a text, without their '\n'.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    const std::size_t end = rest_.find('\n');
    line = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
    return true;
  }

 private:
  std::string_view rest_;
};

}  // namespace

std::span<const LoggedColumn> logged_run_columns() noexcept { return kColumns; }

std::vector<double>& logged_quantity(LoggedRun& run, std::size_t quantity) {
  return member(run, quantity);
}
const std::vector<double>& logged_quantity(const LoggedRun& run, std::size_t quantity) {
  return member(run, quantity);
}

void check_logged_run(const LoggedRun& run) {
  if (run.size() < 2) {
    throw std::invalid_argument("the log has " + std::to_string(run.size()) +
                                " rows: at least two are needed");
  }
  for (std::size_t q = 0; q < kColumns.size(); ++q) {
    const std::vector<double>& column = logged_quantity(run, q);
    const std::string name(kColumns[q].quantity);
    if (!kColumns[q].required && column.empty()) continue;
    if (column.size() != run.size()) {
      throw std::invalid_argument("the log's " + name + " has " + std::to_string(column.size()) +
                                  " rows, its t " + std::to_string(run.size()));
    }
    if (!kColumns[q].required) continue;
    for (std::size_t i = 0; i < column.size(); ++i) {
      if (!std::isfinite(column[i])) {
        throw std::invalid_argument("the log's " + name + " is not finite at row " +
                                    std::to_string(i) +
                                    ": a log with failed samples cannot be replayed");
      }
    }
  }
}

LoggedRun read_logged_run_csv(const std::filesystem::path& file) {
  // A FIFO, a device, a binary (HDF5) file or one larger than the memory: refused by name.
  const std::string text = read_csv_data_file(file, "the logged run");
  LineReader in(text);
  std::string_view line;
  // seaforce's traces open with '#' lines (format, units, the scenario): not data.
  while (in.next(line) && line.starts_with('#')) {
  }
  if (line.empty()) throw std::runtime_error(file.string() + ": no header line");
  const std::string header_text(line);
  std::vector<std::string> header;
  for (const std::string_view name : split(header_text)) header.emplace_back(name);

  // The CSV column of each quantity, or npos when the file has none of its names.
  constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();
  std::array<std::size_t, kColumns.size()> source{};
  for (std::size_t q = 0; q < kColumns.size(); ++q) {
    source[q] = kAbsent;
    for (const std::string_view name : kColumns[q].sources) {
      for (std::size_t c = 0; c < header.size() && source[q] == kAbsent; ++c) {
        std::string_view h = header[c];
        while (!h.empty() && (h.back() == '\r' || h.back() == ' ')) h.remove_suffix(1);
        if (h == name) source[q] = c;
      }
      if (source[q] != kAbsent) break;
    }
    if (source[q] == kAbsent && kColumns[q].required) {
      std::string names;
      for (const std::string_view n : kColumns[q].sources) {
        names += (names.empty() ? "'" : " or '") + std::string(n) + "'";
      }
      throw std::runtime_error(file.string() + ": no column " + names + " (the header is '" +
                               header_text + "')");
    }
  }

  LoggedRun run;
  std::size_t row = 0;
  while (in.next(line)) {
    ++row;
    if (line.empty() || line == "\r" || line.starts_with('#')) continue;
    const std::vector<std::string_view> cells = split(line);
    for (std::size_t q = 0; q < kColumns.size(); ++q) {
      if (source[q] == kAbsent) continue;
      const std::string column(header[source[q]]);
      if (source[q] >= cells.size()) {
        throw std::runtime_error(file.string() + ": row " + std::to_string(row) +
                                 " has no value for column '" + column + "'");
      }
      const std::optional<double> value = parse_cell(cells[source[q]]);
      if (!value) {
        throw std::runtime_error(file.string() + ": row " + std::to_string(row) + ", column '" +
                                 column + "': '" + std::string(cells[source[q]]) +
                                 "' is not a number");
      }
      if (kColumns[q].required && !std::isfinite(*value)) {
        throw std::runtime_error(file.string() + ": row " + std::to_string(row) + ", column '" +
                                 column + "' is not finite: a log with failed samples cannot " +
                                 "be replayed");
      }
      member(run, q).push_back(*value);
    }
  }
  if (run.size() < 2) throw std::runtime_error(file.string() + ": fewer than two rows");
  return run;
}

}  // namespace seaforce
