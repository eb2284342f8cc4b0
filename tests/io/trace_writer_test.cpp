#include "seaforce/io/trace_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "seaforce/core/numeric.hpp"

namespace seaforce::io {
namespace {

// Values whose shortest text is long, tiny, huge or signed, and the non-finite ones.
constexpr double kAwkward[] = {0.1, 1.0 / 3.0, -2.5e-300, 1.7976931348623157e308, -0.0, 4.9e-324};

// Three rows; tau_s holds NaN, +Inf and -Inf (a failed run), w is undefined (PD), tau_r is NaN
// but not marked undefined (a failure, not "not applicable").
Trace awkward_trace() {
  Trace trace(3);
  for (int i = 0; i < 3; ++i) {
    TraceRow row;
    row.t = i / 3000.0;
    row.tau_d = kAwkward[i];
    row.tau_s = i == 0 ? kNaN : i == 1 ? kInf : -kInf;
    row.tau_m = kAwkward[i + 3];
    row.w = kNaN;
    row.tau_r = kNaN;
    row.status = static_cast<std::uint16_t>(i == 2 ? 0x8001 : i);
    trace.record(row);
  }
  trace.mark_undefined(Trace::column_index("w"));
  return trace;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

struct CsvFile {
  std::vector<std::string> comments;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

CsvFile parse(const std::string& text) {
  CsvFile csv;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.starts_with('#')) csv.comments.push_back(line);
  csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

std::string written_csv(const Trace& trace, const TraceFileInfo& info = {}) {
  std::ostringstream out;
  write_trace_csv(out, trace, info);
  return out.str();
}

TEST(TraceCsv, WritesEveryNumberExactlyAndEveryNonFiniteValueByName) {
  const Trace trace = awkward_trace();
  const CsvFile csv = parse(written_csv(trace));
  ASSERT_EQ(csv.header.size(), Trace::kColumns);
  for (std::size_t c = 0; c < Trace::kColumns; ++c)
    EXPECT_EQ(csv.header[c], Trace::columns()[c].name);
  ASSERT_EQ(csv.rows.size(), 3u);
  const std::size_t tau_s = Trace::column_index("tau_s");
  const std::size_t w = Trace::column_index("w");
  const std::size_t tau_r = Trace::column_index("tau_r");
  EXPECT_EQ(csv.rows[0][tau_s], "nan");
  EXPECT_EQ(csv.rows[1][tau_s], "inf");
  EXPECT_EQ(csv.rows[2][tau_s], "-inf");
  for (std::size_t row = 0; row < 3; ++row) {
    ASSERT_EQ(csv.rows[row].size(), Trace::kColumns);
    EXPECT_EQ(csv.rows[row][w], "") << "undefined: an empty cell";
    EXPECT_EQ(csv.rows[row][tau_r], "nan") << "NaN in a defined column is not an empty cell";
    for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
      const double value = trace.value(c, row);
      if (!std::isfinite(value)) continue;
      const double read = std::strtod(csv.rows[row][c].c_str(), nullptr);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(read), std::bit_cast<std::uint64_t>(value))
          << csv.header[c] << " row " << row << ": " << csv.rows[row][c];
    }
  }
  EXPECT_EQ(csv.rows[0][Trace::column_index("tau_d")], "0.1") << "shortest form";
  EXPECT_EQ(csv.rows[2][Trace::column_index("status")], "32769");
}

TEST(TraceCsv, CommentsStateTheUnitsTheDefinedColumnsAndTheScenario) {
  const CsvFile csv = parse(written_csv(awkward_trace(), {"name: \"x\"\nsim:\n  duration: 1\n"}));
  ASSERT_EQ(csv.comments.size(), 6u);
  EXPECT_EQ(csv.comments[0], "# seaforce trace, format 1");
  std::string units = "# units: ";
  std::string defined = "# defined: ";
  for (std::size_t c = 0; c < Trace::kColumns; ++c) {
    units += std::string(c == 0 ? "" : ",") + std::string(Trace::columns()[c].unit);
    defined += std::string(c == 0 ? "" : ",") + (Trace::column_names()[c] == "w" ? "0" : "1");
  }
  EXPECT_EQ(csv.comments[1], units);
  EXPECT_EQ(csv.comments[1].substr(0, 23), "# units: s,Nm,Nm,Nm,Nm,");
  EXPECT_EQ(csv.comments[2], defined);
  EXPECT_EQ(csv.comments[3], "# scenario: name: \"x\"");
  EXPECT_EQ(csv.comments[4], "# scenario: sim:");
  EXPECT_EQ(csv.comments[5], "# scenario:   duration: 1");
}

TEST(TraceColumns, EveryColumnHasItsUnit) {
  ASSERT_EQ(Trace::columns().size(), Trace::kColumns);
  for (std::size_t c = 0; c < Trace::kColumns; ++c) {
    EXPECT_EQ(Trace::columns()[c].name, Trace::column_names()[c]);
    EXPECT_FALSE(Trace::columns()[c].description.empty());
    EXPECT_EQ(Trace::columns()[c].unit.empty(), c == Trace::kDoubleColumns) << c;
  }
  EXPECT_EQ(Trace::columns()[Trace::column_index("theta_h")].unit, "rad");
  EXPECT_EQ(Trace::columns()[Trace::column_index("omega_m")].unit, "rad/s");
  EXPECT_EQ(Trace::columns()[Trace::column_index("w")].unit, "Nm/s");
}

TEST(TraceFormat, NamesRoundTrip) {
  for (const TraceFormat f : kTraceFormats) EXPECT_EQ(parse_trace_format(to_string(f)), f);
  EXPECT_FALSE(parse_trace_format("h5").has_value());
  EXPECT_EQ(trace_file_name(TraceFormat::kHdf5), "trace.h5");
  EXPECT_EQ(trace_file_name(TraceFormat::kCsv), "trace.csv");
}

// Reading back with the HDF5 C library, as any other reader would.
class Hdf5File {
 public:
  explicit Hdf5File(const std::filesystem::path& file)
      : id_(H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~Hdf5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  [[nodiscard]] hid_t id() const { return id_; }

  [[nodiscard]] std::vector<double> doubles(const char* name) const {
    const hid_t d = H5Dopen2(id_, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(d);
    return values;
  }
  [[nodiscard]] std::string text(const char* object, const char* attribute) const {
    const hid_t a = H5Aopen_by_name(id_, object, attribute, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    char* value = nullptr;
    H5Aread(a, type, &value);
    std::string result = value == nullptr ? "" : value;
    H5free_memory(value);
    H5Tclose(type);
    H5Aclose(a);
    return result;
  }
  [[nodiscard]] int integer(const char* object, const char* attribute) const {
    const hid_t a = H5Aopen_by_name(id_, object, attribute, H5P_DEFAULT, H5P_DEFAULT);
    int value = -1;
    H5Aread(a, H5T_NATIVE_INT, &value);
    H5Aclose(a);
    return value;
  }

 private:
  hid_t id_;
};

class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("seaforce_io_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

TEST(TraceHdf5, HoldsEveryColumnExactlyWithUnitsDefinednessAndScenario) {
  const TempDir dir;
  const Trace trace = awkward_trace();
  const std::filesystem::path file = dir.path() / "trace.h5";
  write_trace(file, trace, TraceFormat::kHdf5, {"name: \"x\"\n"});
  const Hdf5File h5(file);
  ASSERT_GE(h5.id(), 0);
  EXPECT_EQ(h5.text(".", "format"), "seaforce trace");
  EXPECT_EQ(h5.integer(".", "format_version"), 1);
  EXPECT_EQ(h5.text(".", "scenario"), "name: \"x\"\n");
  for (std::size_t c = 0; c < Trace::kColumns; ++c) {
    const std::string name(Trace::columns()[c].name);
    const std::vector<double> values = h5.doubles(name.c_str());
    ASSERT_EQ(values.size(), 3u) << name;
    for (std::size_t row = 0; row < 3; ++row) {
      const double expected = trace.value(c, row);
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(values[row])) << name;
      } else {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(values[row]), std::bit_cast<std::uint64_t>(expected))
            << name << " row " << row;
      }
    }
    EXPECT_EQ(h5.text(name.c_str(), "units"), Trace::columns()[c].unit) << name;
    EXPECT_EQ(h5.integer(name.c_str(), "defined"), name == "w" ? 0 : 1) << name;
  }
  EXPECT_TRUE(std::isinf(h5.doubles("tau_s")[2]) && h5.doubles("tau_s")[2] < 0);
}

TEST(TraceHdf5, CompressesTheColumnsThatShrinkAndStoresTheRestPlain) {
  // 20000 rows: a regular time column and an idle one shrink, random mantissas do not.
  Trace trace(20000);
  std::uint64_t state = 12345;
  for (int i = 0; i < 20000; ++i) {
    TraceRow row;
    row.t = i / 3000.0;
    state = state * 6364136223846793005u + 1442695040888963407u;
    row.theta_m = 1.0 + static_cast<double>(state >> 11) * 0x1.0p-53;
    trace.record(row);
  }
  const TempDir dir;
  const std::filesystem::path file = dir.path() / "big.h5";
  write_trace(file, trace, TraceFormat::kHdf5);
  const Hdf5File h5(file);
  const auto deflated = [&](const char* name) {
    const hid_t d = H5Dopen2(h5.id(), name, H5P_DEFAULT);
    const hid_t plist = H5Dget_create_plist(d);
    const bool has = H5Pget_filter_by_id2(plist, H5Z_FILTER_DEFLATE, nullptr, nullptr, nullptr, 0,
                                          nullptr, nullptr) >= 0;
    H5Pclose(plist);
    H5Dclose(d);
    return has;
  };
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // a missing filter is an answer, not an error
  EXPECT_TRUE(deflated("t"));
  EXPECT_TRUE(deflated("tau_contact"));
  EXPECT_FALSE(deflated("theta_m"));
  EXPECT_EQ(h5.doubles("theta_m")[19999], trace.column("theta_m")[19999]);
}

TEST(TraceWriter, AnEmptyTraceIsAValidFileInBothFormats) {
  const TempDir dir;
  const Trace empty(0);
  write_trace(dir.path() / "e.csv", empty, TraceFormat::kCsv);
  write_trace(dir.path() / "e.h5", empty, TraceFormat::kHdf5);
  const Hdf5File h5(dir.path() / "e.h5");
  EXPECT_TRUE(h5.doubles("tau_s").empty());
  EXPECT_EQ(parse(written_csv(empty)).rows.size(), 0u);
}

TEST(TraceWriter, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  const std::filesystem::path missing = "/nonexistent-seaforce-dir/trace";
  for (const TraceFormat f : kTraceFormats) {
    try {
      write_trace(missing, awkward_trace(), f);
      ADD_FAILURE() << "no error for " << to_string(f);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace seaforce::io
