/// seaforce show-config [--config FILE] [--controller NAME] [--set key=value]...
/// Loads and validates a configuration exactly as `simulate` would and prints the effective
/// configuration (every field) as YAML: a quick check of a scenario file.

#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "scenario_options.hpp"
#include "seaforce/config/scenario_yaml.hpp"

namespace seaforce::cli {
namespace {

void add_show_config(CLI::App& app) {
  auto options = std::make_shared<ScenarioOptions>();
  CLI::App* cmd = app.add_subcommand(
      "show-config", "Check a configuration and print it with every field (effective YAML)");
  add_scenario_options(*cmd, *options);
  cmd->callback([options] { std::cout << to_yaml(load_scenario_options(*options)); });
}

const CommandRegistration kShowConfig("show-config", &add_show_config);

}  // namespace
}  // namespace seaforce::cli
