#pragma once
/// Eq. (8) simulated by MuJoCo: the PlantEngine that stands in for seaforce's own plant when
/// sim.engine = mujoco. SimulatedSea's current loop, human model and sensors run on its state
/// exactly as on the builtin engine's.
///
/// Per sub-step (MuJoCo's timestep = control period / plant_substeps), at the state x_k:
///   load     = LinkLoadSource::load(t_k, x_k)                   (the shared human model)
///   inertia  = human body's principal moment along the hinge := base + load.inertia
///   qfrc     = tau_motor dtheta_m/dq - (load.torque_at(x_k) + b_l theta_h') dtheta_h/dq
///   mj_step1 + mj_step2 (semi-implicit Euler, or implicit; mj_step for an RK4 model)
/// The spring, the motor's viscous and Coulomb friction (dof damping and frictionloss), the
/// link bearing (dof damping when the link hinge is on the world) and the obstacle (a MuJoCo
/// contact) are MuJoCo's own elements; the human impedance is a generalised force evaluated at
/// the start of each sub-step, and the human inertia enters the mass matrix through the body
/// inertia (not dof_armature, which in relative coordinates would not move with the link).
///
/// Unless sim.mujoco_use_model_parameters, the constructor writes the scenario's plant into the
/// model: k and d_s into the spring element, Jm as the motor dof's armature on top of the
/// rotor body, Jl into the link body's principal moment, frictions into the dofs, and the
/// contact (contact.position, stiffness, damping) into the obstacle (mujoco_contact.hpp).
///
///   MujocoPlantEngine engine(scenario.plant, scenario.contact, scenario.sim);  // ConfigError
///   SimulatedSea sea(scenario, std::make_unique<MujocoPlantEngine>(...));      // or register:
///   register_mujoco_plant_engine();  // SimulatedSea(scenario) honours sim.engine = mujoco
///
/// All calls after construction are real-time safe: MuJoCo does not allocate in mj_step, its
/// warnings are counted (warnings()) instead of printed, and the motor torque is clamped.

#include <memory>
#include <string>
#include <vector>

#include "seaforce/model/human_parameters.hpp"
#include "seaforce/model/plant_engine.hpp"
#include "seaforce/model/sea_parameters.hpp"
#include "seaforce/mujoco/mujoco_contact.hpp"
#include "seaforce/mujoco/mujoco_model.hpp"
#include "seaforce/mujoco/mujoco_sea_binding.hpp"
#include "seaforce/sim/simulation_parameters.hpp"

namespace seaforce {

struct Scenario;

/// What the MuJoCo model simulates, read back from it after the constructor's edits: equal to
/// the plant section unless sim.mujoco_use_model_parameters.
struct MujocoEffectiveParameters {
  double timestep = 0.0;                ///< MuJoCo's step [s]
  double spring_stiffness = 0.0;        ///< c^2 k_e [Nm/rad]
  double spring_damping = 0.0;          ///< [Nm s/rad]
  double spring_preload = 0.0;          ///< tau_s at theta_m = theta_h [Nm]
  double motor_inertia = 0.0;           ///< [kg m^2]
  double link_inertia = 0.0;            ///< without the human [kg m^2]
  double motor_friction = 0.0;          ///< frictionloss [Nm]
  double motor_viscous_friction = 0.0;  ///< [Nm s/rad]
  double link_viscous_friction = 0.0;   ///< [Nm s/rad]
  bool link_on_rotor = false;           ///< relative coordinates
};

class MujocoPlantEngine final : public PlantEngine {
 public:
  /// Loads sim.mujoco_model (resolve_mjcf_path), binds the SEA, applies the parameters.
  /// Throws ConfigError naming the field on any problem.
  MujocoPlantEngine(const SeaParameters& plant, const ContactParameters& contact,
                    const SimulationParameters& sim);
  /// The same for a whole scenario (validated first).
  explicit MujocoPlantEngine(const Scenario& scenario);

  MujocoPlantEngine(const MujocoPlantEngine&) = delete;
  MujocoPlantEngine& operator=(const MujocoPlantEngine&) = delete;
  ~MujocoPlantEngine() override;

  void reset(const SeaState& state, const LinkLoad& initial_load) noexcept override;
  void advance(double motor_torque, double t_start, double period, int substeps,
               LinkLoadSource& load) noexcept override;

  [[nodiscard]] const SeaState& state() const noexcept override { return state_; }
  [[nodiscard]] double spring_torque() const noexcept override { return spring_torque_; }
  [[nodiscard]] double contact_torque() const noexcept override { return contact_torque_; }
  [[nodiscard]] double human_torque() const noexcept override;
  [[nodiscard]] double link_acceleration() const noexcept override { return link_acceleration_; }

  [[nodiscard]] const MujocoEffectiveParameters& effective_parameters() const noexcept {
    return effective_;
  }
  /// What calibrate_contact() chose (all zero when the contact is off or taken from the model).
  [[nodiscard]] const MujocoContactCalibration& contact_calibration() const noexcept {
    return calibration_;
  }
  [[nodiscard]] const MujocoSeaBinding& binding() const noexcept { return binding_; }
  [[nodiscard]] const std::string& model_path() const noexcept { return path_; }
  [[nodiscard]] const mjModel_& model() const noexcept { return *model_; }
  [[nodiscard]] const mjData_& data() const noexcept { return *data_; }
  /// MuJoCo warnings raised in this engine's data since reset() (bad numbers, full arena...).
  [[nodiscard]] int warnings() const noexcept;
  /// The human's load of the last sub-step.
  [[nodiscard]] const LinkLoad& human_load() const noexcept { return load_; }

 private:
  void apply_parameters(const SeaParameters& plant);
  /// Sets the human body's inertia; true when it changed (the mass matrix must be rebuilt).
  bool set_human_inertia(double inertia) noexcept;
  void apply_forces(const SeaState& s) noexcept;
  /// Forward pass at the current state for the outputs; leaves the position stage valid.
  void finish() noexcept;
  [[nodiscard]] double compute_contact_torque() const noexcept;

  std::string path_;
  MjModelPtr model_;
  MjDataPtr data_;
  MujocoSeaBinding binding_;
  MujocoEffectiveParameters effective_;
  MujocoContactCalibration calibration_;
  std::vector<char> geom_on_link_;  ///< per geom: moves with the link (for contact torque)
  bool use_step1_step2_ = true;     ///< false for an RK4 model: mj_step per sub-step
  bool contact_enabled_ = false;
  double torque_limit_ = 0.0;
  double explicit_link_friction_ = 0.0;  ///< b_l applied as a generalised force [Nm s/rad]
  double extra_spring_damping_ = 0.0;    ///< relative link dof damping of a tendon spring
  double human_base_inertia_ = 0.0;      ///< the human body's own principal moment [kg m^2]
  double applied_human_inertia_ = 0.0;

  double motor_torque_ = 0.0;
  LinkLoad load_;
  bool position_stage_valid_ = false;
  SeaState state_;
  double spring_torque_ = 0.0;
  double contact_torque_ = 0.0;
  double link_acceleration_ = 0.0;
};

/// Makes SimulatedSea(scenario) (and so simulate(), the CLI and Python) build a
/// MujocoPlantEngine when scenario.sim.engine = mujoco. Call it once, before the first
/// simulation (the CLI and the Python module do at start); calling it again is harmless.
void register_mujoco_plant_engine() noexcept;

/// The engine for a scenario whatever its sim.engine: builtin or MuJoCo (ConfigError).
[[nodiscard]] std::unique_ptr<PlantEngine> make_plant_engine(const Scenario& scenario);

}  // namespace seaforce
