#include "seaforce/sim/scenario.hpp"

#include "seaforce/control/adaptive_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_checks.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/model/plant_stability.hpp"

namespace seaforce {

namespace {
// value in [lo, hi], where another field sets the bound (named in unit).
std::optional<ValidationError> outside(std::string path, double value, Range range,
                                       std::string unit) {
  if (range.contains(value)) return std::nullopt;
  return ValidationError{std::move(path), format_number(value), to_string(range), std::move(unit)};
}
}  // namespace

std::optional<std::string> Scenario::validate() const {
  if (auto e = validate_fields()) return e;
  return validate_model();
}

std::optional<ValidationError> Scenario::field_error() const {
  if (auto e = check_fields(*this, "")) return e;
  if (auto e = contact.check("contact")) return e;
  if (auto e = sim.check("sim")) return e;

  // Cross-field checks: each names the field that is out of the range the others set.
  const double period = sim.control_period();
  const double nyquist = 0.5 * sim.control_rate;
  if (human.schedule == HumanSchedule::kHoldRelease) {
    if (auto e = outside("human.release_time", human.release_time, closed(0.0, sim.duration),
                         "s (sim.duration)")) {
      return e;
    }
  }
  if (auto e = outside("reference.start_time", reference.start_time, closed(0.0, sim.duration),
                       "s (sim.duration)")) {
    return e;
  }
  if (reference.kind == ReferenceKind::kChirp && !(reference.start_time < sim.duration)) {
    return ValidationError{"reference.start_time", format_number(reference.start_time), "", "",
                           "leaves no time for the chirp: must be < sim.duration = " +
                               format_number(sim.duration) + " s"};
  }
  const std::string per_rate = "Hz (Nyquist of sim.control_rate)";
  if (auto e = outside("sensors.velocity_cutoff", sensors.velocity_cutoff, closed(0.0, nyquist),
                       per_rate)) {
    return e;
  }
  if (auto e = outside("sensors.acceleration_cutoff", sensors.acceleration_cutoff,
                       closed(0.0, nyquist), per_rate)) {
    return e;
  }
  if (auto e = outside("sensors.pulse_timer_resolution", sensors.pulse_timer_resolution,
                       closed(0.0, sim.substep()), "s (the plant sub-step)")) {
    return e;
  }
  if (auto e = outside("sensors.pulse_timeout", sensors.pulse_timeout, closed(period, 10.0),
                       "s (from one control period)")) {
    return e;
  }
  // Without quantisation there are no counts to read: a reading other than the default would
  // silently do nothing.
  if (sensors.encoder_reading != EncoderReading::kFloor && sensors.encoder_resolution_deg == 0.0) {
    return ValidationError{
        "sensors.encoder_reading",
        std::string(kEncoderReadingNames[static_cast<std::size_t>(sensors.encoder_reading)]), "",
        "",
        "has no effect with sensors.encoder_resolution_deg = 0 (no "
        "quantisation): leave it at floor"};
  }
  return std::nullopt;
}

std::optional<std::string> Scenario::validate_fields() const {
  if (auto e = field_error()) return e->message();
  return controller.validate("controller");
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
