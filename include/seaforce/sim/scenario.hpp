#pragma once
/// Everything that defines one simulated run: the true plant, the human and environment, the
/// sensors, the reference, the controller and the simulation settings. A run is reproducible
/// from a Scenario alone (its seed included). Loaded from YAML by seaforce/config/.

#include <optional>
#include <string>

#include "seaforce/control/controller_config.hpp"
#include "seaforce/core/validation_error.hpp"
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

  /// The layout of a scenario file: every field of every section, the controller's being those
  /// of its kind's law. The field table (config/field_table.hpp) is derived from it.
  template <class V>
  void visit(V& v) {
    v.field("name", name, {.doc = "short identifier of the scenario (file names, reports)"});
    v.field("description", description, {.doc = "one line shown by `seaforce scenarios`"});
    v.section("plant", plant);
    v.section("human", human);
    v.section("contact", contact);
    v.section("sensors", sensors);
    v.section("reference", reference);
    v.section("controller", controller);
    v.section("sim", sim);
  }

  /// The first field out of its declared range (every section, the controller law's fields
  /// included), against a section's own rule (contact.side, sim.duration) or out of the range
  /// another field sets (a release time within the run, a cut-off below Nyquist).
  [[nodiscard]] std::optional<ValidationError> field_error() const;
  /// validate_fields(), then validate_model().
  [[nodiscard]] std::optional<std::string> validate() const;
  /// field_error()'s message, then the rules of the controller's law (its validate()).
  [[nodiscard]] std::optional<std::string> validate_fields() const;
  /// Checks of the model as a whole, for valid fields: the adaptive law's scale against the
  /// plant, and the stability of the plant integrator (plant_stability.hpp).
  [[nodiscard]] std::optional<std::string> validate_model() const;
  /// Throws ConfigError with validate()'s message.
  void validate_or_throw() const;
};

}  // namespace seaforce
