#pragma once
/// A controller on its own as YAML: the content of a scenario file's `controller:` section, for
/// users that configure a controller without a scenario (the C ABI's sf_image_from_yaml(),
/// `seaforce export-firmware`'s controller.yaml).
///
///   ControllerConfig c = load_controller_yaml("kind: ilar\nswitching_gain: 0.4\n", "my.yaml");
///   std::string text = controller_to_yaml(c);   // load_controller_yaml(text, ...) gives c back
///
/// The section is read as in a scenario file, with the same messages (naming the line, the
/// field `controller.X`, the value and the range); the fields it does not set keep the kind's
/// preset, and the nominal model follows the built-in plant's defaults (scenario_builder.hpp).

#include <string>
#include <string_view>

#include "seaforce/control/controller_config.hpp"

namespace seaforce {

/// Reads and validates the section (as ScenarioBuilder::build() does, the law's own rules and
/// the gains derived from `auto` included). Throws ConfigError "<source>:<line>: controller.X
/// = V is out of range: allowed [a, b] unit".
[[nodiscard]] ControllerConfig load_controller_yaml(std::string_view yaml,
                                                    std::string_view source_name);

/// Every field of the kind, the nominal model included, one per line with its unit and
/// meaning as a comment: what load_controller_yaml() reads back as the same configuration.
[[nodiscard]] std::string controller_to_yaml(const ControllerConfig& controller);

}  // namespace seaforce
