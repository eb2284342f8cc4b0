#include "seaforce/rt/trace_record.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace seaforce::rt {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells(1);
  for (const char c : line) {
    if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// Writes r through write_csv_row and reads the line back.
std::vector<std::string> round_trip(const TraceRecord& r) {
  std::FILE* file = std::tmpfile();
  EXPECT_NE(file, nullptr);
  EXPECT_TRUE(write_csv_row(file, r));
  std::rewind(file);
  std::string line;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) line += static_cast<char>(c);
  std::fclose(file);
  EXPECT_FALSE(line.empty());
  EXPECT_EQ(line.back(), '\n');
  line.pop_back();
  return split(line);
}

double parse(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(error, std::errc()) << text;
  EXPECT_EQ(end, text.data() + text.size()) << text;
  return value;
}

TEST(TraceRecord, RowHasOneCellPerHeaderColumn) {
  const std::vector<std::string> header = split(std::string(trace_csv_header()));
  EXPECT_EQ(round_trip(TraceRecord{}).size(), header.size());
}

TEST(TraceRecord, DoublesReadBackBitForBit) {
  // Values that %.9g (the old format) loses: 17 significant digits, subnormals, the extremes,
  // an integer above 2^53, and the sign of zero.
  const std::vector<double> awkward = {0.1 + 0.2,
                                       1.0 / 3.0,
                                       std::nextafter(1.0, 2.0),
                                       std::numeric_limits<double>::denorm_min(),
                                       std::numeric_limits<double>::min(),
                                       -std::numeric_limits<double>::max(),
                                       9007199254740993.0 * 2.0,
                                       -0.0,
                                       123456.78901234567,
                                       1e-300 / 3.0};
  for (const double x : awkward) {
    TraceRecord r;
    r.time = x;
    r.tau_d = x;
    r.tau_s = -x;
    r.theta_m = x * 0.5;
    r.omega_h = std::nextafter(x, 0.0);
    r.tau_command = x;
    r.w = x;
    const std::vector<std::string> cells = round_trip(r);
    ASSERT_EQ(cells.size(), 19u);
    const double expected[] = {r.time,    r.tau_d,   r.tau_s,   r.theta_m,     r.theta_h,
                               r.omega_m, r.omega_h, r.alpha_h, r.tau_command, r.w};
    const int columns[] = {1, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    for (int i = 0; i < 10; ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(parse(cells[columns[i]])),
                std::bit_cast<std::uint64_t>(expected[i]))
          << "column " << columns[i] << ": " << cells[columns[i]] << " for " << x;
    }
  }
}

TEST(TraceRecord, IntegersAreExactAndNanIsNan) {
  TraceRecord r;
  r.cycle = std::numeric_limits<std::uint64_t>::max();
  r.lateness_ns = std::numeric_limits<std::int64_t>::min();
  r.update_ns = -1;
  r.w = std::numeric_limits<double>::quiet_NaN();
  r.conditions = 0xFFFFFFFFu;
  r.controller_status = 0xFFFF;
  r.state = 3;
  r.fresh = 1;
  r.parameter_version = 12345678901234567890ull;
  const std::vector<std::string> cells = round_trip(r);
  ASSERT_EQ(cells.size(), 19u);
  EXPECT_EQ(cells[0], "18446744073709551615");
  EXPECT_EQ(cells[2], "-9223372036854775808");
  EXPECT_EQ(cells[3], "-1");
  EXPECT_TRUE(std::isnan(std::strtod(cells[12].c_str(), nullptr))) << cells[12];
  EXPECT_EQ(cells[13], "4294967295");
  EXPECT_EQ(cells[15], "65535");
  EXPECT_EQ(cells[16], "3");
  EXPECT_EQ(cells[17], "1");
  EXPECT_EQ(cells[18], "12345678901234567890");
}

}  // namespace
}  // namespace seaforce::rt
