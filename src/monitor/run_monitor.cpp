#include "seaforce/monitor/run_monitor.hpp"

namespace seaforce::monitor {

std::vector<GainField> gain_fields(const Scenario& scenario) {
  std::vector<GainField> fields;
  ControllerConfig controller = scenario.controller;  // the walk takes a mutable object
  for (const rt::SettingValue& v : rt::setting_values(controller)) {
    fields.push_back({"controller." + v.path, v.text, std::string(v.spec.unit)});
  }
  return fields;
}

}  // namespace seaforce::monitor
