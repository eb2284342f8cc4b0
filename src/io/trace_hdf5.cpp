// The HDF5 trace writer, on the HDF5 C library. Every column is a 1-D chunked dataset named
// after it; strings are variable-length UTF-8, which h5py returns as str.
//
// Compression is decided per column. Deflate (with the byte shuffle; both filters every HDF5
// reader decodes) shrinks the time, the reference, the quantised measured torque, the status
// bits and an undefined or idle column to between a few percent and a third, but a physical
// state holds random low mantissa bytes: deflate gains about a quarter of its size at about ten
// times the cost of writing it, and on a long run that would make the write the slowest part of
// a simulation. So a column is compressed when a probe of its shuffled bytes deflates to at
// most half (docs/traces.md has the numbers).

#include "trace_hdf5.hpp"

#include <hdf5.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "seaforce/io/column_data.hpp"

namespace seaforce::io::detail {
namespace {

constexpr hsize_t kChunkRows = 1 << 16;  // 512 KiB of doubles: large enough to compress well
// The fastest level: on the compressible columns of a 60 s run, level 6 saves another 0.14 MB.
constexpr unsigned kDeflateLevel = 1;
constexpr int kFormatVersion = 1;
constexpr std::size_t kProbeWindows = 2;  // spread over the column
constexpr std::size_t kProbeRows = 4096;  // per window
constexpr double kCompressWhenRatioBelow = 0.5;

// HDF5's shuffle filter: byte j of element i goes to j * count + i.
void shuffle(const unsigned char* in, std::size_t count, std::size_t size, unsigned char* out) {
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = 0; j < size; ++j) out[j * count + i] = in[i * size + j];
  }
}

// Whether deflate roughly halves the column (see the comment at the top).
bool worth_compressing(const void* values, std::size_t rows, std::size_t size) {
  if (rows == 0) return false;
  const std::size_t window = std::min(rows, kProbeRows);
  const std::size_t windows = rows >= kProbeWindows * window ? kProbeWindows : 1;
  std::vector<unsigned char> shuffled(window * size);
  std::vector<unsigned char> deflated(compressBound(static_cast<uLong>(shuffled.size())));
  std::size_t raw = 0;
  std::size_t compressed = 0;
  for (std::size_t k = 0; k < windows; ++k) {
    const std::size_t first = windows == 1 ? 0 : k * (rows - window) / (windows - 1);
    shuffle(static_cast<const unsigned char*>(values) + first * size, window, size,
            shuffled.data());
    uLongf length = static_cast<uLongf>(deflated.size());
    if (compress2(deflated.data(), &length, shuffled.data(), static_cast<uLong>(shuffled.size()),
                  static_cast<int>(kDeflateLevel)) != Z_OK) {
      return true;  // no verdict: HDF5's own deflate will have its say
    }
    raw += shuffled.size();
    compressed += length;
  }
  return static_cast<double>(compressed) <= kCompressWhenRatioBelow * static_cast<double>(raw);
}

// Owns one HDF5 identifier.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  [[nodiscard]] hid_t get() const noexcept { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; the writer reports errors by exception
// instead, so printing is off while it runs.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

class Writer {
 public:
  explicit Writer(const std::filesystem::path& file) : name_(file.string()) {}

  hid_t check(hid_t id, const char* what) const {
    if (id < 0) throw std::runtime_error(name_ + ": cannot write the HDF5 trace: " + what);
    return id;
  }

  void string_attribute(hid_t object, const char* name, std::string_view value) const {
    const std::string text(value);
    const char* pointer = text.c_str();
    const Id type(string_type(), H5Tclose);
    const Id space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
    const Id attribute(
        check(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    check(H5Awrite(attribute.get(), type.get(), &pointer), name);
  }

  void string_list_attribute(hid_t object, const char* name,
                             const std::vector<const char*>& values) const {
    const Id type(string_type(), H5Tclose);
    const hsize_t size = values.size();
    const Id space(check(H5Screate_simple(1, &size, nullptr), "list space"), H5Sclose);
    const Id attribute(
        check(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    check(H5Awrite(attribute.get(), type.get(), values.data()), name);
  }

  void int_attribute(hid_t object, const char* name, int value) const {
    const Id space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
    const Id attribute(
        check(H5Acreate2(object, name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
        H5Aclose);
    check(H5Awrite(attribute.get(), H5T_NATIVE_INT, &value), name);
  }

  // One column: a 1-D dataset of `rows` values of file type `stored` read from memory as
  // `in_memory`, with its unit, meaning and whether it is defined.
  void column(hid_t file, const ColumnData& data, hid_t stored, hid_t in_memory, const void* values,
              hsize_t rows) const {
    const TraceColumn& column = data.column;
    const bool compress = worth_compressing(values, rows, H5Tget_size(in_memory));
    const hsize_t unlimited = H5S_UNLIMITED;
    const Id space(check(H5Screate_simple(1, &rows, &unlimited), "dataspace"), H5Sclose);
    const Id properties(check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
    const hsize_t chunk = std::clamp<hsize_t>(rows, 1, kChunkRows);
    check(H5Pset_chunk(properties.get(), 1, &chunk), "chunking");
    if (compress) {
      check(H5Pset_shuffle(properties.get()), "shuffle filter");
      check(H5Pset_deflate(properties.get(), kDeflateLevel), "deflate filter");
    }
    const std::string name(column.name);
    const Id dataset(check(H5Dcreate2(file, name.c_str(), stored, space.get(), H5P_DEFAULT,
                                      properties.get(), H5P_DEFAULT),
                           name.c_str()),
                     H5Dclose);
    if (rows > 0) {
      check(H5Dwrite(dataset.get(), in_memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, values),
            name.c_str());
    }
    string_attribute(dataset.get(), "units", column.unit);
    string_attribute(dataset.get(), "description", column.description);
    int_attribute(dataset.get(), "defined", data.defined ? 1 : 0);
  }

  const std::string& name() const noexcept { return name_; }

 private:
  hid_t string_type() const {
    const hid_t type = check(H5Tcopy(H5T_C_S1), "string type");
    if (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0) {
      H5Tclose(type);
      check(-1, "string type");
    }
    return type;
  }

  std::string name_;
};

// The file type (little-endian, as the simulator has always written) and memory type of a
// column's values.
struct Types {
  hid_t stored;
  hid_t in_memory;
};
Types types_of(std::span<const double>) { return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE}; }
Types types_of(std::span<const std::int64_t>) { return {H5T_STD_I64LE, H5T_NATIVE_INT64}; }
Types types_of(std::span<const std::uint64_t>) { return {H5T_STD_U64LE, H5T_NATIVE_UINT64}; }
Types types_of(std::span<const std::uint32_t>) { return {H5T_STD_U32LE, H5T_NATIVE_UINT32}; }
Types types_of(std::span<const std::uint16_t>) { return {H5T_STD_U16LE, H5T_NATIVE_UINT16}; }
Types types_of(std::span<const std::uint8_t>) { return {H5T_STD_U8LE, H5T_NATIVE_UINT8}; }

}  // namespace

void write_trace_hdf5(const std::filesystem::path& file, const Trace& trace,
                      const TraceFileInfo& info) {
  const auto columns = Trace::columns();
  std::vector<double> undefined;  // the NaN column an undefined column is stored as
  std::vector<ColumnData> data;
  for (std::size_t c = 0; c < Trace::kDoubleColumns; ++c) {
    const bool defined = trace.is_defined(c);
    if (!defined && undefined.empty()) undefined.assign(trace.size(), std::nan(""));
    data.push_back({columns[c], defined,
                    std::span<const double>(defined ? trace.column(c).data() : undefined.data(),
                                            trace.size())});
  }
  data.push_back({columns[Trace::kDoubleColumns], true,
                  std::span<const std::uint16_t>(trace.status().data(), trace.size())});
  write_columns_hdf5(file, data, info);
}

}  // namespace seaforce::io::detail

namespace seaforce::io {

void write_columns_hdf5(const std::filesystem::path& file, std::span<const ColumnData> columns,
                        const TraceFileInfo& info) {
  using detail::Id;
  const detail::Writer w(file);
  const auto length = [](const ColumnData& c) {
    return std::visit([](auto values) { return values.size(); }, c.values);
  };
  const std::size_t rows = columns.empty() ? 0 : length(columns.front());
  for (const ColumnData& c : columns) {
    if (length(c) != rows) {
      w.check(-1, ("column " + std::string(c.column.name) + " has " + std::to_string(length(c)) +
                   " rows, " + std::string(columns.front().column.name) + " has " +
                   std::to_string(rows))
                      .c_str());
    }
  }
  const detail::QuietErrors quiet;
  // Creation order is tracked so that readers that honour it list the columns as the CSV does.
  const Id creation(w.check(H5Pcreate(H5P_FILE_CREATE), "file properties"), H5Pclose);
  w.check(H5Pset_link_creation_order(creation.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "creation order");
  const Id h5(w.check(H5Fcreate(w.name().c_str(), H5F_ACC_TRUNC, creation.get(), H5P_DEFAULT),
                      "cannot create the file"),
              H5Fclose);

  std::vector<const char*> names;
  std::vector<std::string> name_text;  // NUL-terminated copies of the string_views
  name_text.reserve(columns.size());
  for (const ColumnData& c : columns)
    names.push_back(name_text.emplace_back(c.column.name).c_str());
  w.string_attribute(h5.get(), "format", "seaforce trace");
  w.int_attribute(h5.get(), "format_version", detail::kFormatVersion);
  w.string_list_attribute(h5.get(), "columns", names);
  if (!info.scenario.empty()) w.string_attribute(h5.get(), "scenario", info.scenario);

  for (const ColumnData& c : columns) {
    std::visit(
        [&](auto values) {
          const detail::Types t = detail::types_of(values);
          w.column(h5.get(), c, t.stored, t.in_memory, values.data(), rows);
        },
        c.values);
  }
  if (H5Fflush(h5.get(), H5F_SCOPE_LOCAL) < 0) w.check(-1, "flush");
}

}  // namespace seaforce::io
