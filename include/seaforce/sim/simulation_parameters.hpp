#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"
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

  template <class V>
  void visit(V& v) {
    v.field("duration", duration, {"s", positive(3600.0), "length of the run"});
    v.field("control_rate", control_rate,
            {"Hz", closed(100.0, 1.0e5), "controller frequency (zero-order hold)"});
    v.field("plant_substeps", plant_substeps,
            {"", closed(1, kMaxPlantSubsteps), "plant integration steps per control period"});
    v.field("integrator", integrator,
            {.doc = "rk4: classical Runge-Kutta; exact: zero-order-hold exact discretisation of "
                    "the linear part; exact_events: the same with the motor's Coulomb friction "
                    "stops and breakaways located exactly"});
    v.field("engine", engine,
            {.doc = "builtin: seaforce's plant; mujoco: a MuJoCo model (when built with it)"});
    v.field("mujoco_model", mujoco_model,
            {.doc = "MJCF file for the mujoco engine; empty = the shipped one"});
    v.field("mujoco_motor_joint", mujoco_motor_joint,
            {.doc = "MJCF hinge of the rotor (theta_m, takes the motor torque)"});
    v.field("mujoco_link_joint", mujoco_link_joint,
            {.doc = "MJCF hinge whose body is the link (theta_h)"});
    v.field("mujoco_spring", mujoco_spring,
            {.doc = "MJCF fixed tendon or hinge whose stiffness is the spring k"});
    v.field("mujoco_human_body", mujoco_human_body,
            {.doc = "MJCF body carrying the human inertia; empty = the link body"});
    v.field("mujoco_obstacle_geom", mujoco_obstacle_geom,
            {.doc = "MJCF geom of the impact test's obstacle; empty = none"});
    v.field("mujoco_use_model_parameters", mujoco_use_model_parameters,
            {.doc = "true: the MJCF is the truth; false: plant and contact overwrite its "
                    "stiffness, inertias, frictions and contact"});
    v.field("seed", seed, {.doc = "seeds every random source of the run"});
  }

  /// The first field outside its declared range, or a run shorter than one control period.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "sim") const;
  /// check()'s message.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sim") const;
};

}  // namespace seaforce
