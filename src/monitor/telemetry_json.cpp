#include "seaforce/monitor/telemetry_json.hpp"

#include <nlohmann/json.hpp>

#include "seaforce/rt/safety_fault.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/trace_values.hpp"

namespace seaforce::monitor {
namespace {

using nlohmann::json;

json fault_names(std::uint32_t bits) {
  json names = json::array();
  const rt::FaultSet set(bits);
  for (const rt::SafetyFault f : rt::kAllSafetyFaults) {
    if (set.has(f)) names.push_back(std::string(rt::to_string(f)));
  }
  return names;
}

std::vector<std::size_t> column_indices() {
  std::vector<std::size_t> indices;
  for (const std::string& name : telemetry_column_names()) {
    indices.push_back(*rt::trace_column_index(name));  // the test checks every name exists
  }
  return indices;
}

json link_json(const rt::LinkCounters& c) {
  return {{"sent", c.sent},
          {"send_errors", c.send_errors},
          {"received", c.datagrams},
          {"accepted", c.accepted},
          {"dropped", c.dropped_total()},
          {"lost", c.lost},
          {"duplicates", c.duplicates},
          {"old", c.old},
          {"foreign", c.foreign}};
}

}  // namespace

const std::vector<std::string>& telemetry_column_names() {
  // The list: t, tau_d, tau_s, tau_m (the command), w and the status, with what the
  // page needs to place a fault (conditions, latched) and a retune (parameter_version).
  static const std::vector<std::string> names = {"cycle",       "time",
                                                 "tau_d",       "tau_s",
                                                 "tau_command", "w",
                                                 "state",       "conditions",
                                                 "latched",     "controller_status",
                                                 "fresh",       "parameter_version",
                                                 "lateness_ns"};
  return names;
}

std::string meta_json(const MonitorMeta& m) {
  json columns = json::array();
  for (const std::string& name : telemetry_column_names()) {
    const TraceColumn& c = rt::trace_columns()[*rt::trace_column_index(name)];
    columns.push_back({{"name", std::string(c.name)},
                       {"unit", std::string(c.unit)},
                       {"description", std::string(c.description)}});
  }
  json faults = json::array();
  for (const rt::SafetyFault f : rt::kAllSafetyFaults) faults.push_back(std::string(to_string(f)));
  json states = json::array();
  for (const auto s : {rt::SupervisorState::kDisabled, rt::SupervisorState::kEnabling,
                       rt::SupervisorState::kActive, rt::SupervisorState::kFault}) {
    states.push_back(std::string(rt::to_string(s)));
  }
  json gains = json::array();
  for (const GainField& g : m.gains) {
    gains.push_back({{"path", g.path}, {"value", g.value}, {"unit", g.unit}});
  }
  return json{{"scenario", m.scenario},
              {"controller", m.controller},
              {"hardware", m.hardware},
              {"control_rate", m.control_rate},
              {"telemetry_rate", m.telemetry_rate},
              {"duration", m.duration},
              {"torque_limit", m.torque_limit},
              {"columns", columns},
              {"faults", faults},
              {"states", states},
              {"gains", gains}}
      .dump();
}

std::string frame_json(const rt::TelemetryFrame& f, std::uint64_t sequence) {
  static const std::vector<std::size_t> indices = column_indices();
  json values = json::array();
  for (const std::size_t i : indices) values.push_back(rt::trace_value(f.record, i));  // NaN: null
  const auto state = static_cast<rt::SupervisorState>(f.record.state);
  return json{{"seq", sequence},
              {"values", values},
              {"state", std::string(rt::to_string(state))},
              {"latched", fault_names(f.record.latched)},
              {"conditions", fault_names(f.record.conditions)},
              {"change", f.change},
              {"wakeup",
               {{"count", f.wakeup.count},
                {"p50_us", f.wakeup.p50_us},
                {"p99_us", f.wakeup.p99_us},
                {"max_us", f.wakeup.max_us}}},
              {"link", link_json(f.link)},
              {"records", f.records_seen},
              {"frames_dropped", f.frames_dropped}}
      .dump();
}

std::string fault_names_json(std::uint32_t bits) { return fault_names(bits).dump(); }

}  // namespace seaforce::monitor
