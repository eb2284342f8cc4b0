#include "seaforce/sim/scenario.hpp"

#include "seaforce/control/adaptive_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/model/plant_stability.hpp"

namespace seaforce {

std::optional<std::string> Scenario::validate() const {
  if (auto e = validate_fields()) return e;
  return validate_model();
}

std::optional<std::string> Scenario::validate_fields() const {
  if (auto e = plant.validate("plant")) return e;
  if (auto e = human.validate("human")) return e;
  if (auto e = contact.validate("contact")) return e;
  if (auto e = sensors.validate("sensors")) return e;
  if (auto e = reference.validate("reference")) return e;
  if (auto e = controller.validate("controller")) return e;
  if (auto e = sim.validate("sim")) return e;

  // Cross-field checks: each names the field that is out of the range the others set.
  const double period = sim.control_period();
  const double nyquist = 0.5 * sim.control_rate;
  Validator v;
  if (human.schedule == HumanSchedule::kHoldRelease) {
    v.in_range("human.release_time", human.release_time, 0.0, sim.duration, "s (sim.duration)");
  }
  v.in_range("reference.start_time", reference.start_time, 0.0, sim.duration, "s (sim.duration)");
  if (reference.kind == ReferenceKind::kChirp) {
    v.require(reference.start_time < sim.duration, "reference.start_time",
              "= " + format_number(reference.start_time) +
                  " leaves no time for the chirp: must be < sim.duration = " +
                  format_number(sim.duration) + " s");
  }
  v.in_range("sensors.velocity_cutoff", sensors.velocity_cutoff, 0.0, nyquist,
             "Hz (Nyquist of sim.control_rate)")
      .in_range("sensors.acceleration_cutoff", sensors.acceleration_cutoff, 0.0, nyquist,
                "Hz (Nyquist of sim.control_rate)")
      .in_range("sensors.pulse_timer_resolution", sensors.pulse_timer_resolution, 0.0,
                sim.substep(), "s (the plant sub-step)")
      .in_range("sensors.pulse_timeout", sensors.pulse_timeout, period, 10.0,
                "s (from one control period)");
  return v.error();
}

std::optional<std::string> Scenario::validate_model() const {
  if (const auto* adaptive = std::get_if<AdaptiveController::Parameters>(&controller.law())) {
    if (auto e = adaptive_law_scale_error(adaptive->nominal, adaptive->tracking_bandwidth,
                                          "controller")) {
      return e;
    }
  }
  // Last: a bad plant integrator is refused here, before a run that would end in NaN.
  return integrator_stability_error(plant, human, contact, sim.plant_integration());
}

void Scenario::validate_or_throw() const {
  if (const auto error = validate()) throw ConfigError(*error);
}

}  // namespace seaforce
