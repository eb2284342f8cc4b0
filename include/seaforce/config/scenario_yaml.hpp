#pragma once
/// Scenario <-> YAML. The layout is the struct layout: top-level sections name, description,
/// plant, human, contact, sensors, reference, controller (with nominal, resonator, stw, pid, pd,
/// adaptive) and sim; keys are the C++ field names (field_table.hpp; docs/configuration.md).
/// Nothing is ever silently defaulted: an unknown or duplicate key, a value of the wrong type,
/// NaN, Inf, an out-of-range or inconsistent value, an unreadable or malformed file all throw
/// seaforce::ConfigError naming the file, the line, the field, the value and what is allowed.
///
///   Scenario s = load_scenario("configs/fig6_ila.yaml");
///   apply_override(s, "controller.switching_gain=0.2");
///   std::ofstream("effective.yaml") << to_yaml(s);   // load_scenario(...) gives s back

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// Loads and validates a scenario file. Fields the file does not set keep their defaults, except
/// the controller's nominal model, which follows the plant (scenario_builder.hpp).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file);
/// The same, then the overrides ("dotted.key=value") in order, before the nominal-model rule and
/// validation: `--set plant.spring_stiffness=2` moves the nominal stiffness too unless the file
/// or another override sets it.
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& file,
                                     std::span<const std::string> overrides);
/// Loads YAML text; source_name stands for the file in messages.
[[nodiscard]] Scenario load_scenario_string(std::string_view yaml, std::string_view source_name);

/// Sets exactly one field of an existing scenario from "dotted.key=value" (the nominal model does
/// not follow: s is taken as a whole). Checks the key and the value's type, not ranges: call
/// s.validate_or_throw() after the last override.
void apply_override(Scenario& scenario, std::string_view assignment);

/// Every field, in table order, one section per block, with the unit and a short description as
/// comments. load_scenario_string(to_yaml(s), ...) gives s back field by field.
[[nodiscard]] std::string to_yaml(const Scenario& scenario);

}  // namespace seaforce
