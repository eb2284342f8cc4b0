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

  /// validate_fields(), then validate_model().
  [[nodiscard]] std::optional<std::string> validate() const;
  /// Every section's validate(), then cross-field checks (e.g. a release time within the run):
  /// each message starts with the path of the field it is about.
  [[nodiscard]] std::optional<std::string> validate_fields() const;
  /// Checks of the model as a whole, for valid fields: the adaptive law's scale against the
  /// plant, and the stability of the plant integrator (plant_stability.hpp).
  [[nodiscard]] std::optional<std::string> validate_model() const;
  /// Throws ConfigError with validate()'s message.
  void validate_or_throw() const;
};

}  // namespace seaforce
