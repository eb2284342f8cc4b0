#include "scenario_options.hpp"

#include "seaforce/config/config_file.hpp"
#include "seaforce/config/scenario_builder.hpp"

namespace seaforce::cli {

void add_scenario_options(CLI::App& command, ScenarioOptions& options) {
  command.add_option(
      "-c,--config", options.config,
      "Scenario file (YAML, docs/configuration.md): a regular UTF-8 file of at most " +
          std::to_string(kMaxConfigFileBytes >> 20) + " MiB; default: built-in defaults");
  command.add_option("--controller", options.controller,
                     "Controller kind (sm, ism, ila, ilar, stw, pid, pd, adaptive): "
                     "same as --set controller.kind=NAME");
  command
      .add_option("-s,--set", options.overrides,
                  "Override one field, e.g. --set controller.switching_gain=0.2 "
                  "(repeatable, applied in order after --config and --controller)")
      ->take_all()
      ->allow_extra_args(false);
}

Scenario load_scenario_options(const ScenarioOptions& options) {
  ScenarioBuilder builder;
  return load_scenario_options(options, builder).scenario;
}

LoadedScenario load_scenario_options(const ScenarioOptions& options, ScenarioBuilder& builder) {
  if (!options.config.empty()) builder.merge_file(options.config);
  if (!options.controller.empty()) {
    builder.set("controller.kind", options.controller, "--controller '" + options.controller + "'");
  }
  for (const std::string& o : options.overrides) builder.apply_override(o);
  return {builder.build(), builder.section_entries()};
}

}  // namespace seaforce::cli
