#include "seaforce/rt/trace_values.hpp"

#include <limits>

namespace seaforce::rt {

double trace_value(const TraceRecord& r, std::size_t index) noexcept {
  // In trace_columns()' order; tests/rt/trace_values_test.cpp checks it against write_csv_row().
  switch (index) {
    case 0:
      return static_cast<double>(r.cycle);
    case 1:
      return r.time;
    case 2:
      return static_cast<double>(r.lateness_ns);
    case 3:
      return static_cast<double>(r.update_ns);
    case 4:
      return r.tau_d;
    case 5:
      return r.tau_s;
    case 6:
      return r.theta_m;
    case 7:
      return r.theta_h;
    case 8:
      return r.omega_m;
    case 9:
      return r.omega_h;
    case 10:
      return r.alpha_h;
    case 11:
      return r.tau_command;
    case 12:
      return r.w;
    case 13:
      return static_cast<double>(r.conditions);
    case 14:
      return static_cast<double>(r.latched);
    case 15:
      return static_cast<double>(r.controller_status);
    case 16:
      return static_cast<double>(r.state);
    case 17:
      return static_cast<double>(r.fresh);
    case 18:
      return static_cast<double>(r.parameter_version);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

std::optional<std::size_t> trace_column_index(std::string_view name) noexcept {
  const auto columns = trace_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace seaforce::rt
