#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "seaforce/model/plant_integration.hpp"

namespace seaforce {

struct SimulationParameters {
  /// The largest sim.plant_substeps allowed [-].
  static constexpr int kMaxPlantSubsteps = PlantIntegration::kMaxSubsteps;

  double duration = 3.0;         ///< [s]
  double control_rate = 3000.0;  ///< controller frequency, zero-order hold [Hz]
  int plant_substeps = 4;        ///< plant integration steps per control period [-]
  PlantIntegrator integrator = PlantIntegrator::kRk4;
  PlantEngineKind engine = PlantEngineKind::kBuiltin;
  std::string mujoco_model;  ///< MJCF path for the MuJoCo engine; empty = the shipped one
  // How the MuJoCo engine finds the SEA in the MJCF (docs/mujoco.md); resolved and checked when
  // the engine is built, which throws ConfigError naming the field.
  std::string mujoco_motor_joint = "motor";  ///< hinge of the rotor: theta_m, takes tau_motor
  std::string mujoco_link_joint = "link";    ///< hinge whose body is the link: theta_h
  std::string mujoco_spring = "spring";      ///< fixed tendon or hinge whose stiffness is k
  std::string mujoco_human_body = "hand";    ///< carries the human inertia; empty = the link body
  std::string mujoco_obstacle_geom = "obstacle";  ///< the impact test's body; empty = none
  /// false: the plant and contact sections overwrite the MJCF's stiffness, inertias, frictions
  /// and contact; true: the MJCF is the truth (the engine reports its effective parameters).
  bool mujoco_use_model_parameters = false;
  std::uint64_t seed = 1;  ///< seeds every random source of the run

  [[nodiscard]] double control_period() const noexcept { return 1.0 / control_rate; }
  /// Plant integration step: control_period() / plant_substeps [s].
  [[nodiscard]] double substep() const noexcept { return control_period() / plant_substeps; }
  /// Control periods in a run: duration * control_rate, rounded to the nearest integer [-].
  [[nodiscard]] std::size_t control_steps() const noexcept {
    const double n = duration * control_rate + 0.5;
    return n > 0.0 ? static_cast<std::size_t>(n) : 0;
  }
  /// What the plant engine needs of these settings.
  [[nodiscard]] PlantIntegration plant_integration() const noexcept {
    return {engine, integrator, control_period(), plant_substeps};
  }
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sim") const;
};

}  // namespace seaforce
