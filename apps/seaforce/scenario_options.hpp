#pragma once
/// The options every verb that runs a scenario shares:
///   --config FILE.yaml   (optional; default: the built-in defaults)
///   --controller NAME    (shorthand for --set controller.kind=NAME)
///   --set dotted.key=value  (repeatable, applied in order)
/// and the one way to turn them into a validated Scenario.
///
///   auto options = std::make_shared<ScenarioOptions>();
///   add_scenario_options(*cmd, *options);
///   cmd->callback([options] { Scenario s = load_scenario_options(*options); ... });

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::cli {

struct ScenarioOptions {
  std::string config;                  ///< empty: the built-in defaults
  std::string controller;              ///< empty: as the configuration says
  std::vector<std::string> overrides;  ///< "dotted.key=value"
};

/// Adds --config, --controller and --set to a verb; the options write into `options`, which must
/// outlive the parse (keep it in a shared_ptr captured by the verb's callback).
void add_scenario_options(CLI::App& command, ScenarioOptions& options);

/// The file, then --controller, then every --set, then the nominal-model rule and validation
/// (ScenarioBuilder). Throws ConfigError naming the source and the field.
[[nodiscard]] Scenario load_scenario_options(const ScenarioOptions& options);

/// A scenario and the entries of the sections its builder accepted (accept_section()).
struct LoadedScenario {
  Scenario scenario;
  std::vector<ScenarioBuilder::SectionEntry> entries;
};
/// The same, through a builder prepared by the caller (e.g. with a section accepted).
[[nodiscard]] LoadedScenario load_scenario_options(const ScenarioOptions& options,
                                                   ScenarioBuilder& builder);

}  // namespace seaforce::cli
