#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace seaforce {

enum class PlantIntegrator : std::uint8_t {
  kRk4,    ///< classical Runge-Kutta on each sub-step, friction applied as a velocity impulse
  kExact,  ///< zero-order-hold exact discretisation of the linear part, friction as for RK4
};

enum class PlantEngineKind : std::uint8_t {
  kBuiltin,  ///< seaforce's own plant (model/)
  kMujoco,   ///< a MuJoCo model (models/), when built with SEAFORCE_WITH_MUJOCO
};

struct SimulationParameters {
  double duration = 3.0;        ///< [s]
  double control_rate = 3000.0; ///< controller frequency, zero-order hold [Hz]
  int plant_substeps = 4;       ///< plant integration steps per control period [-]
  PlantIntegrator integrator = PlantIntegrator::kRk4;
  PlantEngineKind engine = PlantEngineKind::kBuiltin;
  std::string mujoco_model;     ///< MJCF path for the MuJoCo engine; empty = the shipped one
  std::uint64_t seed = 1;       ///< seeds every random source of the run

  [[nodiscard]] double control_period() const noexcept { return 1.0 / control_rate; }
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sim") const;
};

}  // namespace seaforce
