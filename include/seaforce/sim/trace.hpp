#pragma once
/// The record of one closed-loop run: one row per control period, stored as preallocated,
/// contiguous columns (column-major), so recording never allocates and a CSV writer or Python
/// (numpy views) reads whole columns.
///
///   Trace trace(scenario.sim);                        // allocates control_steps() rows
///   trace.record(row);                                // real-time safe
///   std::span<const double> tau_s = trace.column("tau_s");
///
/// Columns (units): t [s], tau_d [Nm], tau_s [Nm] (true), tau_s_meas [Nm]
/// (k_nominal (theta_m_meas - theta_h_meas)), tau_m [Nm] (the command), tau_m_delivered [Nm]
/// (what the motor delivered over the period that starts at t), theta_m, theta_h [rad],
/// omega_m, omega_h [rad/s] (true), w [Nm/s] (NaN where undefined), tau_r [Nm] (NaN where
/// undefined), tau_contact [Nm], tau_human [Nm], status (uint16 StatusFlag bits).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "seaforce/sim/simulation_parameters.hpp"

namespace seaforce {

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
    const double fields[kDoubleColumns] = {
        row.t,           row.tau_d,    row.tau_s,   row.tau_s_meas, row.tau_m, row.tau_m_delivered,
        row.theta_m,     row.theta_h,  row.omega_m, row.omega_h,    row.w,     row.tau_r,
        row.tau_contact, row.tau_human};
    for (std::size_t c = 0; c < kDoubleColumns; ++c) base[c * capacity_] = fields[c];
    status_[size_] = row.status;
    ++size_;
    return true;
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }

  /// "t", "tau_d", ..., "tau_human", "status".
  [[nodiscard]] static std::span<const std::string_view> column_names() noexcept;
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
};

}  // namespace seaforce
