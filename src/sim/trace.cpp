#include "seaforce/sim/trace.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace seaforce {

namespace {
// In TraceRow order. The units are what every writer states (CSV comments, HDF5 attributes).
constexpr std::array<TraceColumn, Trace::kColumns> kTable = {{
    {"t", "s", "time at the start of the control period"},
    {"tau_d", "Nm", "desired spring torque (the reference)"},
    {"tau_s", "Nm", "true spring torque"},
    {"tau_s_meas", "Nm", "measured spring torque, k_nominal (theta_m_meas - theta_h_meas)"},
    {"tau_m", "Nm", "motor torque command"},
    {"tau_m_delivered", "Nm", "motor torque delivered over the period that starts at t"},
    {"theta_m", "rad", "true motor-side position"},
    {"theta_h", "rad", "true human-side position"},
    {"omega_m", "rad/s", "true motor-side velocity"},
    {"omega_h", "rad/s", "true human-side velocity"},
    {"w", "Nm/s", "sliding variable of the sliding-mode controllers"},
    {"tau_r", "Nm", "reference-model torque of the adaptive controller"},
    {"tau_contact", "Nm", "torque of the environment contact on the link"},
    {"tau_human", "Nm", "torque of the human on the link, inertial term included"},
    {"status", "", "controller status, the integer of its StatusFlag bits"},
}};

constexpr std::array<std::string_view, Trace::kColumns> kNames = [] {
  std::array<std::string_view, Trace::kColumns> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kTable[i].name;
  return names;
}();

std::size_t index_of(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return i;
  }
  return kNames.size();
}
}  // namespace

Trace::Trace(std::size_t capacity)
    : capacity_(capacity), values_(kDoubleColumns * capacity), status_(capacity) {}

std::span<const std::string_view> Trace::column_names() noexcept { return kNames; }

std::span<const TraceColumn> Trace::columns() noexcept { return kTable; }

std::size_t Trace::column_index(std::string_view name) noexcept { return index_of(name); }

bool Trace::is_double_column(std::string_view name) noexcept {
  return index_of(name) < kDoubleColumns;
}

std::span<const double> Trace::column(std::string_view name) const {
  const std::size_t c = index_of(name);
  if (c == kDoubleColumns) {
    throw std::out_of_range("trace column \"status\" holds uint16 flags: use Trace::status()");
  }
  if (c >= kDoubleColumns) {
    throw std::out_of_range("unknown trace column \"" + std::string(name) + "\"");
  }
  return column(c);
}

std::optional<Trace::NonFiniteValue> Trace::first_non_finite() const noexcept {
  std::optional<NonFiniteValue> first;
  for (std::size_t c = 0; c < kDoubleColumns; ++c) {
    if (undefined_[c]) continue;
    const std::size_t rows = first ? first->row : size_;
    const double* values = values_.data() + c * capacity_;
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(values[i])) {
        first = NonFiniteValue{c, i, values[i]};
        break;
      }
    }
  }
  return first;
}

TraceRow Trace::row(std::size_t i) const noexcept {
  const auto v = [&](std::size_t c) { return values_[c * capacity_ + i]; };
  return {v(0), v(1), v(2),  v(3),  v(4),  v(5),  v(6),      v(7),
          v(8), v(9), v(10), v(11), v(12), v(13), status_[i]};
}

}  // namespace seaforce
