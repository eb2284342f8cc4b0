#include "seaforce/rt/recorded_trace.hpp"

#include <span>

namespace seaforce::rt {

void RecordedTrace::reserve(std::size_t records) {
  cycle_.reserve(records);
  time_.reserve(records);
  lateness_ns_.reserve(records);
  update_ns_.reserve(records);
  for (auto* v : {&tau_d_, &tau_s_, &theta_m_, &theta_h_, &omega_m_, &omega_h_, &alpha_h_,
                  &tau_command_, &w_}) {
    v->reserve(records);
  }
  conditions_.reserve(records);
  latched_.reserve(records);
  controller_status_.reserve(records);
  state_.reserve(records);
  fresh_.reserve(records);
  parameter_version_.reserve(records);
}

void RecordedTrace::append(const TraceRecord& r) {
  cycle_.push_back(r.cycle);
  time_.push_back(r.time);
  lateness_ns_.push_back(r.lateness_ns);
  update_ns_.push_back(r.update_ns);
  tau_d_.push_back(r.tau_d);
  tau_s_.push_back(r.tau_s);
  theta_m_.push_back(r.theta_m);
  theta_h_.push_back(r.theta_h);
  omega_m_.push_back(r.omega_m);
  omega_h_.push_back(r.omega_h);
  alpha_h_.push_back(r.alpha_h);
  tau_command_.push_back(r.tau_command);
  w_.push_back(r.w);
  conditions_.push_back(r.conditions);
  latched_.push_back(r.latched);
  controller_status_.push_back(r.controller_status);
  state_.push_back(r.state);
  fresh_.push_back(r.fresh);
  parameter_version_.push_back(r.parameter_version);
}

std::vector<io::ColumnData> RecordedTrace::columns() const {
  const io::ColumnValues values[] = {
      std::span<const std::uint64_t>(cycle_),
      std::span<const double>(time_),
      std::span<const std::int64_t>(lateness_ns_),
      std::span<const std::int64_t>(update_ns_),
      std::span<const double>(tau_d_),
      std::span<const double>(tau_s_),
      std::span<const double>(theta_m_),
      std::span<const double>(theta_h_),
      std::span<const double>(omega_m_),
      std::span<const double>(omega_h_),
      std::span<const double>(alpha_h_),
      std::span<const double>(tau_command_),
      std::span<const double>(w_),
      std::span<const std::uint32_t>(conditions_),
      std::span<const std::uint32_t>(latched_),
      std::span<const std::uint16_t>(controller_status_),
      std::span<const std::uint8_t>(state_),
      std::span<const std::uint8_t>(fresh_),
      std::span<const std::uint64_t>(parameter_version_),
  };
  static_assert(std::size(values) == 19);
  const std::span<const TraceColumn> names = trace_columns();
  std::vector<io::ColumnData> columns;
  columns.reserve(names.size());
  for (std::size_t c = 0; c < names.size(); ++c) columns.push_back({names[c], true, values[c]});
  return columns;
}

}  // namespace seaforce::rt
