// The real-time trace as HDF5: the logging thread keeps every record it writes to the CSV, and the
// HDF5 file written from what it kept holds the same numbers, column for column, with the units
// of trace_columns() and the layout seaforce.load_trace reads.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "seaforce/io/column_data.hpp"
#include "seaforce/rt/recorded_trace.hpp"
#include "seaforce/rt/spsc_ring.hpp"
#include "seaforce/rt/trace_logger.hpp"

namespace seaforce::rt {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("seaforce_rt_h5_" + std::to_string(::getpid()) + "_" + name);
}

// Values that exercise every column type: NaN and a negative update time, large counters and
// doubles that need all 17 digits.
TraceRecord record(std::uint64_t i) {
  TraceRecord r;
  r.cycle = i + (std::uint64_t{1} << 40);
  r.time = static_cast<double>(i) / 3000.0;
  r.lateness_ns = static_cast<std::int64_t>(i % 7) * 1000 - 3000;
  r.update_ns = i % 5 == 0 ? -1 : static_cast<std::int64_t>(400 + i);
  r.tau_d = std::sin(0.01 * static_cast<double>(i));
  r.tau_s = 0.1 + 1e-13 * static_cast<double>(i);
  r.theta_m = -1.0 / 3.0 * static_cast<double>(i);
  r.theta_h = 1e-300 * static_cast<double>(i);
  r.omega_m = 2.5;
  r.omega_h = -0.0;
  r.alpha_h = 1e300;
  r.tau_command = std::cos(0.02 * static_cast<double>(i));
  r.w = i % 3 == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.7 * static_cast<double>(i);
  r.conditions = static_cast<std::uint32_t>(i % 4);
  r.latched = static_cast<std::uint32_t>(i >> 4) | 0x80000000u;
  r.controller_status = static_cast<std::uint16_t>(i & 0xffff);
  r.state = static_cast<std::uint8_t>(i % 3);
  r.fresh = static_cast<std::uint8_t>(i % 2);
  r.parameter_version = i / 100;
  return r;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string string_attribute(hid_t object, const char* name) {
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  char* text = nullptr;
  H5Aread(attribute, type, &text);
  std::string value = text == nullptr ? "" : text;
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attribute);
  return value;
}

TEST(RecordedTraceHdf5, HoldsTheNumbersOfTheCsvColumnForColumn) {
  constexpr std::uint64_t kRecords = 5000;  // more than a probe window, fewer than a chunk
  const auto csv = temp_file("trace.csv");
  const auto h5 = temp_file("trace.h5");
  SpscRing<TraceRecord> ring(1024);
  RecordedTrace kept;
  {
    TraceLogger logger(ring, csv.string(), &kept);
    logger.start();
    for (std::uint64_t i = 0; i < kRecords; ++i) {
      while (!ring.try_push(record(i))) std::this_thread::yield();
    }
    logger.finish();
    EXPECT_FALSE(logger.write_failed());
  }
  ASSERT_EQ(kept.size(), kRecords);
  io::write_columns_hdf5(h5, kept.columns(), {"name: test\n"});

  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), kRecords + 1);
  const auto columns = trace_columns();
  ASSERT_EQ(rows[0].size(), columns.size());

  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attribute(file, "format"), "seaforce trace");
  EXPECT_EQ(string_attribute(file, "scenario"), "name: test\n");
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string name(columns[c].name);
    SCOPED_TRACE(name);
    EXPECT_EQ(rows[0][c], name);
    const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    ASSERT_GE(dataset, 0);
    EXPECT_EQ(string_attribute(dataset, "units"), columns[c].unit);
    EXPECT_EQ(string_attribute(dataset, "description"), columns[c].description);
    const hid_t type = H5Dget_type(dataset);
    const bool is_float = H5Tget_class(type) == H5T_FLOAT;
    const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
    H5Tclose(type);
    // Each column is read back in the widest type of its class and compared with the CSV text.
    std::vector<double> doubles(kRecords);
    std::vector<std::int64_t> signed_values(kRecords);
    std::vector<std::uint64_t> unsigned_values(kRecords);
    herr_t status = -1;
    if (is_float) {
      status = H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, doubles.data());
    } else if (is_signed) {
      status =
          H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, signed_values.data());
    } else {
      status = H5Dread(dataset, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                       unsigned_values.data());
    }
    ASSERT_GE(status, 0);
    H5Dclose(dataset);
    for (std::size_t i = 0; i < kRecords; ++i) {
      const std::string& cell = rows[i + 1][c];
      if (is_float) {
        const double expected = std::strtod(cell.c_str(), nullptr);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(doubles[i]), std::bit_cast<std::uint64_t>(expected))
            << "row " << i << ": " << doubles[i] << " vs " << cell;
      } else if (is_signed) {
        ASSERT_EQ(signed_values[i], std::strtoll(cell.c_str(), nullptr, 10)) << "row " << i;
      } else {
        ASSERT_EQ(unsigned_values[i], std::strtoull(cell.c_str(), nullptr, 10)) << "row " << i;
      }
    }
  }
  H5Fclose(file);
  std::filesystem::remove(csv);
  std::filesystem::remove(h5);
}

TEST(RecordedTraceHdf5, ColumnsOfDifferentLengthAreRefused) {
  const std::vector<double> two{1.0, 2.0};
  const std::vector<double> three{1.0, 2.0, 3.0};
  const std::vector<io::ColumnData> columns = {
      {trace_columns()[1], true, std::span<const double>(two)},
      {trace_columns()[4], true, std::span<const double>(three)}};
  const auto h5 = temp_file("ragged.h5");
  EXPECT_THROW(io::write_columns_hdf5(h5, columns), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(h5));
}

}  // namespace
}  // namespace seaforce::rt
