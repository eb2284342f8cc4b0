// Example 08: identifying the actuator and the hand from a log, with the library. The "hardware"
// is a simulation whose truth we know: a held hand driven by a 1-15 Hz chirp, the prototype's
// encoders (0.018 deg a count) with 2e-5 rad of noise on top. From the log alone (command and
// encoder readings), six plant and hand fields are fitted from starts 25-40 % off (as
// 08_identify_actuator.py does).
//
//   build/examples/08_identify_actuator

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/identification/identification.hpp"
#include "seaforce/identification/simulated_log.hpp"

int main() {
  using namespace seaforce;
  Scenario truth;
  for (const auto& [path, value] : std::vector<std::pair<std::string, std::string>>{
           {"human.schedule", "held"},
           {"plant.spring_stiffness", "1.2"},
           {"plant.motor_inertia", "0.00045"},
           {"plant.motor_friction", "0.05"},
           {"plant.torque_constant", "0.4"},
           {"human.stiffness", "8"},
           {"human.damping", "0.12"},
           {"human.inertia", "0.002"},
           {"reference.kind", "chirp"},
           {"reference.amplitude", "0.2"},
           {"reference.frequency", "1"},
           {"reference.frequency_end", "15"},
           {"sensors.encoder_resolution_deg", "0.018"},
           {"sensors.angle_noise", "2e-5"},
           {"sim.duration", "2"},
       }) {
    set_field(truth, path, value);
  }
  truth.validate_or_throw();
  const LoggedRun log = simulate_logged_run(truth);

  // The starting guesses: each fitted field off by a factor.
  const std::vector<std::pair<std::string, double>> start_factors = {
      {"plant.spring_stiffness", 1.3}, {"plant.motor_inertia", 0.75}, {"plant.motor_friction", 1.6},
      {"human.stiffness", 0.7},        {"human.damping", 1.4},        {"human.inertia", 0.6}};
  Scenario start = truth;
  for (const auto& [path, factor] : start_factors) {
    set_field(start, path, format_number(get_number_field(truth, path) * factor));
  }
  std::vector<FittedParameter> parameters;
  for (const auto& [path, factor] : start_factors) {
    parameters.push_back(
        fitted_parameter(start, path == "plant.motor_friction" ? path + "=0:0.5" : path));
  }
  const IdentificationResult r = identify(start, log, parameters);
  if (!r.solver.converged) {
    std::printf("the fit did not converge: %s\n", r.solver.message.c_str());
    return 1;
  }
  std::printf("%zu rows; %s after %d iterations, %zu replays\n", log.size(),
              r.solver.termination.c_str(), r.solver.iterations, r.solver.simulations);
  std::printf("%-24s%10s%10s%12s%9s  95 %% interval\n", "field", "true", "start", "estimate",
              "error");
  for (const ParameterEstimate& e : r.estimates) {
    const double true_value = get_number_field(truth, e.parameter.path);
    std::printf("%-24s%10.4g%10.4g%12.6g%+8.4f%%  [%.6g, %.6g] %s\n", e.parameter.path.c_str(),
                true_value, e.parameter.initial, e.estimate,
                100.0 * (e.estimate / true_value - 1.0), e.interval_lower, e.interval_upper,
                std::string(to_string(e.identifiability)).c_str());
  }
  for (const SignalFit& s : r.signals) {
    std::printf("residual RMS %s: %.4g -> %.4g %s\n", s.name.c_str(), s.rms_initial, s.rms_fitted,
                s.unit.c_str());
  }
  return 0;
}
