#pragma once
/// The record of one closed-loop run: one row per control period, stored as preallocated,
/// contiguous columns (column-major), so recording never allocates and a CSV writer or Python
/// (numpy views) reads whole columns.
///
///   Trace trace(scenario.sim);                        // allocates control_steps() rows
///   trace.record(row);                                // real-time safe
///   std::span<const double> tau_s = trace.column("tau_s");
///
/// The columns, their units and meanings are declared once, in Trace::columns() (the table in
/// src/sim/trace.cpp): t, tau_d, tau_s, tau_s_meas, tau_m, tau_m_delivered, theta_m, theta_h,
/// omega_m, omega_h, w, tau_r, tau_contact, tau_human (doubles) and status (uint16 StatusFlag
/// bits). The trace writers (seaforce/io/trace_writer.hpp) and Python take units from there.
///
/// Undefined versus failed. A column can be marked undefined for the run (w for a controller
/// without a sliding variable, tau_r for all but the adaptive one; simulate() marks them): its
/// NaN means "not applicable". A NaN or Inf anywhere else is a failed value, and
/// first_non_finite() finds the first one.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "seaforce/sim/simulation_parameters.hpp"

namespace seaforce {

/// One column of a Trace as writers and readers see it.
struct TraceColumn {
  std::string_view name;
  std::string_view unit;  ///< SI symbol ("s", "Nm", "rad", "rad/s", "Nm/s"); empty for status
  std::string_view description;
};

struct TraceRow {
  double t = 0.0;
  double tau_d = 0.0;
  double tau_s = 0.0;
  double tau_s_meas = 0.0;
  double tau_m = 0.0;
  double tau_m_delivered = 0.0;
  double theta_m = 0.0;
  double theta_h = 0.0;
  double omega_m = 0.0;
  double omega_h = 0.0;
  double w = 0.0;
  double tau_r = 0.0;
  double tau_contact = 0.0;
  double tau_human = 0.0;
  std::uint16_t status = 0;
};

class Trace {
 public:
  /// The double columns, in TraceRow order; status is the last column of column_names().
  static constexpr std::size_t kDoubleColumns = 14;
  static constexpr std::size_t kColumns = kDoubleColumns + 1;

  /// Room for `capacity` rows.
  explicit Trace(std::size_t capacity = 0);
  /// Room for the control_steps() of a run.
  explicit Trace(const SimulationParameters& sim) : Trace(sim.control_steps()) {}

  /// Forgets the rows, keeps the memory.
  void clear() noexcept { size_ = 0; }
  /// Appends a row; false (and nothing stored) when full.
  bool record(const TraceRow& row) noexcept {
    if (size_ == capacity_) return false;
    double* base = values_.data() + size_;
    const std::array<double, kDoubleColumns> fields = double_values(row);
    for (std::size_t c = 0; c < kDoubleColumns; ++c) base[c * capacity_] = fields[c];
    status_[size_] = row.status;
    ++size_;
    return true;
  }

  /// A row's double columns, in column order.
  [[nodiscard]] static std::array<double, kDoubleColumns> double_values(
      const TraceRow& row) noexcept {
    return {row.t,           row.tau_d,           row.tau_s,   row.tau_s_meas,
            row.tau_m,       row.tau_m_delivered, row.theta_m, row.theta_h,
            row.omega_m,     row.omega_h,         row.w,       row.tau_r,
            row.tau_contact, row.tau_human};
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }

  /// "t", "tau_d", ..., "tau_human", "status".
  [[nodiscard]] static std::span<const std::string_view> column_names() noexcept;
  /// Name, unit and meaning of every column, in column_names() order.
  [[nodiscard]] static std::span<const TraceColumn> columns() noexcept;
  /// The index of a column name in column_names(), kColumns for an unknown name.
  [[nodiscard]] static std::size_t column_index(std::string_view name) noexcept;
  /// True for the 14 double columns; false for "status" and unknown names.
  [[nodiscard]] static bool is_double_column(std::string_view name) noexcept;
  /// A double column's recorded rows. Throws std::out_of_range for an unknown name or "status"
  /// (use status()).
  [[nodiscard]] std::span<const double> column(std::string_view name) const;
  /// The double column with index c < kDoubleColumns.
  [[nodiscard]] std::span<const double> column(std::size_t c) const noexcept {
    return {values_.data() + c * capacity_, size_};
  }
  [[nodiscard]] std::span<const std::uint16_t> status() const noexcept {
    return {status_.data(), size_};
  }
  /// Marks double column c < kDoubleColumns as undefined for this run (see above).
  void mark_undefined(std::size_t c) noexcept {
    if (c < kDoubleColumns) undefined_[c] = true;
  }
  /// False for a column marked undefined; true for every other column (status included).
  [[nodiscard]] bool is_defined(std::size_t c) const noexcept {
    return c >= kDoubleColumns || !undefined_[c];
  }

  /// A NaN or Inf in a defined column.
  struct NonFiniteValue {
    std::size_t column = 0;  ///< index into column_names()
    std::size_t row = 0;
    double value = 0.0;
  };
  /// The earliest row holding a non-finite value in a defined column (the leftmost such column
  /// of that row), or nullopt when every defined value is finite.
  [[nodiscard]] std::optional<NonFiniteValue> first_non_finite() const noexcept;

  /// Any column (status converted) at a row, for writers that treat all columns alike.
  [[nodiscard]] double value(std::size_t column, std::size_t row) const noexcept {
    return column < kDoubleColumns ? values_[column * capacity_ + row]
                                   : static_cast<double>(status_[row]);
  }
  /// Row i < size().
  [[nodiscard]] TraceRow row(std::size_t i) const noexcept;

 private:
  std::size_t capacity_;
  std::size_t size_ = 0;
  std::vector<double> values_;  // kDoubleColumns * capacity_, column-major
  std::vector<std::uint16_t> status_;
  std::array<bool, kDoubleColumns> undefined_{};
};

}  // namespace seaforce
