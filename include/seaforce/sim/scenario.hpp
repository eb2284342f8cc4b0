#pragma once
/// Everything that defines one simulated run: the true plant, the human and environment, the
/// sensors, the reference, the controller and the simulation settings. A run is reproducible
/// from a Scenario alone (its seed included). Loaded from YAML by seaforce/config/.

#include <optional>
#include <string>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/sea_parameters.hpp"
#include "seaforce/sim/reference_parameters.hpp"
#include "seaforce/sim/sensor_parameters.hpp"
#include "seaforce/sim/simulation_parameters.hpp"

namespace seaforce {

struct Scenario {
  std::string name = "default";  ///< a short identifier
  std::string description;       ///< one line for `seaforce scenarios`
  SeaParameters plant;
  HumanParameters human;
  ContactParameters contact;
  SensorParameters sensors;
  ReferenceParameters reference;
  ControllerConfig controller;
  SimulationParameters sim;

  /// Every section's validate(), then cross-field checks (e.g. a release time within the run).
  [[nodiscard]] std::optional<std::string> validate() const;
  /// Throws ConfigError with validate()'s message.
  void validate_or_throw() const;
};

}  // namespace seaforce
