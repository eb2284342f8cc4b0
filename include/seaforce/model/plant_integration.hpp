#pragma once
/// How a plant engine integrates the plant over one control period: the engine, its integrator
/// and the sub-steps. The model's own description of what sim.engine, sim.integrator,
/// sim.plant_substeps and sim.control_rate set (SimulationParameters::plant_integration()), so
/// that model/ needs nothing of sim/.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "seaforce/core/assert.hpp"

namespace seaforce {

enum class PlantIntegrator : std::uint8_t {
  kRk4,    ///< classical Runge-Kutta on each sub-step, friction applied as a velocity impulse
  kExact,  ///< zero-order-hold exact discretisation of the linear part, friction as for RK4
  /// Zero-order hold of the linear part with Coulomb friction as a torque: each sub-step is split
  /// at the instants the motor stops and breaks away, located on the exact solution
  /// (model/sea_plant.hpp).
  kExactEvents,
};
inline constexpr std::array<std::string_view, 3> kPlantIntegratorNames = {"rk4", "exact",
                                                                          "exact_events"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(PlantIntegrator) noexcept {
  return kPlantIntegratorNames;
}

enum class PlantEngineKind : std::uint8_t {
  kBuiltin,  ///< seaforce's own plant (model/)
  kMujoco,   ///< a MuJoCo model (models/), when built with SEAFORCE_WITH_MUJOCO
};
inline constexpr std::array<std::string_view, 2> kPlantEngineNames = {"builtin", "mujoco"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(PlantEngineKind) noexcept {
  return kPlantEngineNames;
}

struct PlantIntegration {
  /// The most sub-steps per control period allowed [-].
  static constexpr int kMaxSubsteps = 1000;

  PlantEngineKind engine = PlantEngineKind::kBuiltin;
  PlantIntegrator integrator = PlantIntegrator::kRk4;
  double control_period = 1.0 / 3000.0;  ///< [s]
  int substeps = 4;                      ///< integration steps per control period [-]

  /// The integration step: control_period / substeps [s].
  [[nodiscard]] double substep() const noexcept {
    SEAFORCE_ASSERT(substeps > 0);
    return control_period / substeps;
  }
};

}  // namespace seaforce
