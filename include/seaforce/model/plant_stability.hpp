#pragma once
/// Is the builtin plant's integrator stable for this plant, human and contact?
///
/// One sub-step of the smooth part x' = A x + B u (sea_plant.hpp) multiplies each mode of A by
///   kRk4:   R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24,  z = h lambda
///   kExact: exp(z), |exp(z)| <= 1 for every mode of the passive plant (Re lambda <= 0)
/// RK4 is stable when |R(h lambda)| <= 1 for every eigenvalue lambda of A, for every load
/// impedance the run can meet: the human's over its schedule (held, released and the blends of
/// a release ramp), each with the contact pushing when it is enabled, each with the motor free
/// and, with Coulomb friction, stuck. On the imaginary axis this is h |lambda| <= 2 sqrt(2), on
/// the negative real axis h |lambda| <= 2.785. Beyond it the run grows without bound and ends in
/// NaN, whatever the controller does.
///
///   const PlantStability s = plant_stability(scenario.plant, scenario.human, scenario.contact,
///                                            scenario.sim.plant_integration());
///   if (auto problem = integrator_stability_error(...)) throw ConfigError(*problem);

#include <complex>
#include <optional>
#include <string>

#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/plant_integration.hpp"
#include "seaforce/model/sea_parameters.hpp"

namespace seaforce {

struct PlantStability {
  /// The eigenvalue of largest modulus over every load [1/s], and the load it belongs to.
  std::complex<double> fastest_mode;
  std::string fastest_load;
  /// max |R(h lambda)| over every eigenvalue and load for the run's integrator and sub-step h;
  /// <= 1 (to round-off) is stable [-].
  double amplification = 0.0;
  /// The smallest sim.plant_substeps at which RK4 is stable at this control rate, or 0 when
  /// even PlantIntegration::kMaxSubsteps is not enough.
  int rk4_substeps_needed = 0;
  [[nodiscard]] bool stable() const noexcept { return amplification <= 1.0 + kTolerance; }

  /// Round-off allowance on |R| (a rigid-body mode has R = 1 exactly) [-].
  static constexpr double kTolerance = 1.0e-9;
};

/// The analysis above for the builtin engine with sim.integrator and sim.substep()
/// (SimulationParameters::plant_integration()).
[[nodiscard]] PlantStability plant_stability(const SeaParameters& plant,
                                             const HumanParameters& human,
                                             const ContactParameters& contact,
                                             const PlantIntegration& sim);

/// nullopt when the integrator is stable; otherwise the refusal, naming the integrator, the
/// fastest mode, the sub-step and the remedies (enough sim.plant_substeps, or sim.integrator =
/// exact). Only the builtin engine is checked (MuJoCo has its own integrator).
[[nodiscard]] std::optional<std::string> integrator_stability_error(
    const SeaParameters& plant, const HumanParameters& human, const ContactParameters& contact,
    const PlantIntegration& sim);

}  // namespace seaforce
