#include "seaforce/config/controller_yaml.hpp"

#include <sstream>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/config/scenario_yaml.hpp"
#include "seaforce/core/assert.hpp"

namespace seaforce {

ControllerConfig load_controller_yaml(std::string_view yaml, std::string_view source_name) {
  ScenarioBuilder builder;
  builder.merge_section_yaml("controller", yaml, source_name);
  return builder.build().controller;
}

std::string controller_to_yaml(const ControllerConfig& controller) {
  // The scenario writer's `controller:` block, one level up: one writer of fields as YAML.
  Scenario scenario;
  scenario.controller = controller;
  std::istringstream whole(to_yaml(scenario));
  std::string out = "# seaforce controller: the `controller:` section of a scenario file.\n";
  bool inside = false;
  for (std::string line; std::getline(whole, line);) {
    if (!inside) {
      inside = line == "controller:";
      continue;
    }
    if (!line.starts_with("  ")) break;
    out += line.substr(2) + "\n";
  }
  SEAFORCE_DEMAND(inside, "to_yaml() wrote no controller section");
  return out;
}

}  // namespace seaforce
