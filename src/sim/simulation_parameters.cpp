#include "seaforce/sim/simulation_parameters.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

std::optional<std::string> SimulationParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.positive("duration", duration, 3600.0, "s")
      .in_range("control_rate", control_rate, 100.0, 1.0e5, "Hz")
      .in_range_int("plant_substeps", plant_substeps, 1, kMaxPlantSubsteps)
      .require(integrator == PlantIntegrator::kRk4 || integrator == PlantIntegrator::kExact ||
                   integrator == PlantIntegrator::kExactEvents,
               "integrator", "unknown value: allowed rk4, exact, exact_events")
      .require(engine == PlantEngineKind::kBuiltin || engine == PlantEngineKind::kMujoco, "engine",
               "unknown value: allowed builtin, mujoco");
  if (v.ok()) {
    v.require(duration * control_rate >= 1.0, "duration",
              "= " + format_number(duration) + " s is shorter than one control period (" +
                  format_number(1.0 / control_rate) + " s)");
  }
  return v.error();
}

}  // namespace seaforce
