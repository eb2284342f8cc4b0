#include "seaforce/mujoco/mujoco_plant_engine.hpp"

#include <mujoco/mujoco.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/simulated_sea.hpp"

namespace seaforce {

namespace {

// Dry friction as MuJoCo's frictionloss constraint: the reference time constant is the
// smallest the solver accepts (2 steps, mjDSBL_REFSAFE) and the impedance is high, so that a
// stuck rotor behaves like the builtin plant's sticking impulse rather than creeping. With the
// defaults (0.02 s, I = 0.9) a rotor held by less than the friction creeps under a damper of
// about I m~ B / (1 - I) = 0.4 Nm s/rad (docs/mujoco.md).
constexpr double kFrictionTimeConstantSteps = 2.0;
constexpr double kFrictionImpedance = 0.99;

void require_finite_positive(double value, const char* field, const char* unit) {
  Validator("sim").positive(field, value, 1.0, unit).throw_if_invalid();
}

// MuJoCo copies the mass matrix of "simple" bodies (a lone hinge through the centre of mass)
// from dof_M0, computed once by mj_setConst, so that later edits of body_inertia and
// dof_armature would be ignored for them. The engine edits both at run time (the human
// inertia), so it turns the shortcut off: the general path is exact for every body.
void make_mass_matrix_follow_inertias(mjModel& m) noexcept {
  for (int b = 0; b < m.nbody; ++b) m.body_simple[b] = 0;
  for (int i = 0; i < m.nv; ++i) m.dof_simplenum[i] = 0;
}

}  // namespace

MujocoPlantEngine::MujocoPlantEngine(const Scenario& scenario)
    : MujocoPlantEngine((scenario.validate_or_throw(), scenario.plant), scenario.contact,
                        scenario.sim) {}

MujocoPlantEngine::MujocoPlantEngine(const SeaParameters& plant, const ContactParameters& contact,
                                     const SimulationParameters& sim) {
  if (const auto error = plant.validate()) throw ConfigError(*error);
  if (const auto error = contact.validate()) throw ConfigError(*error);
  // Building this engine is choosing it, whatever sim.engine says: check the settings as the
  // MuJoCo engine's, so that its mujoco_* fields are read and the builtin's integrator is not.
  SimulationParameters as_mujoco = sim;
  as_mujoco.engine = PlantEngineKind::kMujoco;
  if (const auto error = as_mujoco.validate()) throw ConfigError(*error);
  require_finite_positive(sim.substep(), "substep", "s");
  silence_mujoco_warnings();

  path_ = resolve_mjcf_path(sim.mujoco_model, "sim.mujoco_model");
  model_ = load_mjcf(path_, "sim.mujoco_model");
  data_ = make_data(*model_);
  mjModel& m = *model_;
  mjData& d = *data_;

  m.opt.timestep = sim.substep();
  // Contact rows are read column by column (contact torque, calibration): dense Jacobian.
  m.opt.jacobian = mjJAC_DENSE;
  use_step1_step2_ = m.opt.integrator != mjINT_RK4;
  torque_limit_ = plant.motor_torque_limit;

  binding_ = bind_sea(m, d, sim, path_);
  make_mass_matrix_follow_inertias(m);
  if (!sim.mujoco_use_model_parameters) apply_parameters(plant);

  const bool spring_is_link_joint =
      binding_.spring_kind == MujocoSpringKind::kJoint && binding_.spring_id == binding_.link_joint;
  if (binding_.link_on_rotor && !spring_is_link_joint) {
    extra_spring_damping_ = m.dof_damping[binding_.link_dof];
  }

  // invweight0 and friends for the final inertias (the contact's A~ comes from them).
  mj_setConst(&m, &d);
  make_mass_matrix_follow_inertias(m);

  contact_enabled_ = contact.enabled;
  if (!contact.enabled) {
    disable_obstacle(m, binding_);
    // The scenario is the truth: no environment contact at all, and no collision detection
    // (about half of a step's cost in sea_wood.xml).
    if (!sim.mujoco_use_model_parameters) m.opt.disableflags |= mjDSBL_CONTACT;
  } else if (binding_.obstacle_geom < 0) {
    throw ConfigError("sim.mujoco_obstacle_geom = '" + sim.mujoco_obstacle_geom +
                      "' is not a geom of " + path_ + ", and contact.enabled needs one");
  } else if (!sim.mujoco_use_model_parameters) {
    calibration_ = calibrate_contact(m, d, binding_, contact);
  }

  geom_on_link_.assign(static_cast<std::size_t>(m.ngeom), 0);
  for (int g = 0; g < m.ngeom; ++g) {
    for (int body = m.geom_bodyid[g]; body > 0; body = m.body_parentid[body]) {
      if (body == binding_.link_body) geom_on_link_[static_cast<std::size_t>(g)] = 1;
    }
  }

  human_base_inertia_ = m.body_inertia[3 * binding_.human_body + binding_.human_axis];
  applied_human_inertia_ = 0.0;

  const MujocoInertias inertias = effective_inertias(m, d, binding_);
  effective_.timestep = m.opt.timestep;
  effective_.spring_stiffness =
      binding_.spring_coefficient * binding_.spring_coefficient * binding_.element_stiffness(m);
  effective_.spring_damping =
      binding_.spring_coefficient * binding_.spring_coefficient * binding_.element_damping(m) +
      extra_spring_damping_;
  effective_.spring_preload = binding_.spring_torque(m, SeaState{});
  effective_.motor_inertia = inertias.motor;
  effective_.link_inertia = inertias.link;
  effective_.motor_friction = m.dof_frictionloss[binding_.motor_dof];
  effective_.motor_viscous_friction = m.dof_damping[binding_.motor_dof];
  effective_.link_viscous_friction =
      (binding_.link_on_rotor ? 0.0 : m.dof_damping[binding_.link_dof]) + explicit_link_friction_;
  effective_.link_on_rotor = binding_.link_on_rotor;

  reset({}, {});
}

MujocoPlantEngine::~MujocoPlantEngine() = default;

void MujocoPlantEngine::apply_parameters(const SeaParameters& plant) {
  mjModel& m = *model_;
  mjData& d = *data_;
  const MujocoSeaBinding& b = binding_;
  const double c2 = b.spring_coefficient * b.spring_coefficient;

  // Spring: tau_s = c^2 k_e (theta_m - theta_h) + c^2 d_e (rates), no preload.
  if (b.spring_kind == MujocoSpringKind::kTendon) {
    m.tendon_stiffness[b.spring_id] = plant.spring_stiffness / c2;
    m.tendon_damping[b.spring_id] = plant.spring_damping / c2;
    m.tendon_lengthspring[b.spring_id] = b.spring_length0;
    m.tendon_frictionloss[b.spring_id] = 0.0;
  } else {
    m.jnt_stiffness[b.spring_id] = plant.spring_stiffness / c2;
    m.dof_damping[m.jnt_dofadr[b.spring_id]] = plant.spring_damping / c2;
    m.qpos_spring[m.jnt_qposadr[b.spring_id]] = b.spring_length0;
  }

  // Motor: viscous and Coulomb friction on its dof; the dof velocity is theta_m'.
  m.dof_damping[b.motor_dof] = plant.motor_viscous_friction;
  m.dof_frictionloss[b.motor_dof] = plant.motor_friction;
  m.dof_solref[mjNREF * b.motor_dof] = kFrictionTimeConstantSteps * m.opt.timestep;
  m.dof_solref[mjNREF * b.motor_dof + 1] = 1.0;
  const double friction_solimp[mjNIMP] = {kFrictionImpedance, kFrictionImpedance, 0.001, 0.5, 2.0};
  mju_copy(m.dof_solimp + mjNIMP * b.motor_dof, friction_solimp, mjNIMP);

  // Link bearing: dof damping is theta_h' only when the link hinge is on the world; on the
  // rotor its dof velocity is the spring's twist rate, so b_l becomes a generalised force.
  m.dof_frictionloss[b.link_dof] = 0.0;
  if (b.link_on_rotor) {
    explicit_link_friction_ = plant.link_viscous_friction;
    if (b.spring_kind == MujocoSpringKind::kTendon) m.dof_damping[b.link_dof] = 0.0;
  } else {
    m.dof_damping[b.link_dof] = plant.link_viscous_friction;
    explicit_link_friction_ = 0.0;
  }

  // Inertias: Jm through the motor dof's armature, Jl through the link body's principal moment
  // (both add linearly to the effective inertias of theta_m and theta_h).
  const MujocoInertias before = effective_inertias(m, d, b);
  const double armature = m.dof_armature[b.motor_dof] + plant.motor_inertia - before.motor;
  if (armature < 0.0) {
    throw ConfigError("plant.motor_inertia = " + format_number(plant.motor_inertia) +
                      " kg m^2 is below the rotor's own inertia in " + path_ + " (" +
                      format_number(before.motor - m.dof_armature[b.motor_dof]) +
                      " kg m^2); lighten the rotor body there");
  }
  m.dof_armature[b.motor_dof] = armature;
  if (b.link_axis < 0) {
    throw ConfigError("sim.mujoco_link_joint = '" +
                      std::string(mj_id2name(&m, mjOBJ_JOINT, b.link_joint)) + "' in " + path_ +
                      ": no principal axis of the link body's inertia is parallel to the hinge, "
                      "so plant.link_inertia cannot be written into it");
  }
  double& moment = m.body_inertia[3 * b.link_body + b.link_axis];
  const double new_moment = moment + plant.link_inertia - before.link;
  if (!(new_moment > 0.0)) {
    throw ConfigError("plant.link_inertia = " + format_number(plant.link_inertia) +
                      " kg m^2 is below what the link's mass alone gives in " + path_ + " (" +
                      format_number(before.link - moment) + " kg m^2 about the hinge)");
  }
  moment = new_moment;

  const MujocoInertias after = effective_inertias(m, d, b);
  if (std::fabs(after.motor - plant.motor_inertia) > 1e-9 * plant.motor_inertia ||
      std::fabs(after.link - plant.link_inertia) > 1e-9 * plant.link_inertia) {
    throw ConfigError("plant.link_inertia: writing the inertias into " + path_ +
                      " gave Jm = " + format_number(after.motor) +
                      ", Jl = " + format_number(after.link) + " kg m^2");
  }
}

bool MujocoPlantEngine::set_human_inertia(double inertia) noexcept {
  const double value = is_finite(inertia) && inertia > 0.0 ? inertia : 0.0;
  if (value == applied_human_inertia_) return false;
  applied_human_inertia_ = value;
  model_->body_inertia[3 * binding_.human_body + binding_.human_axis] = human_base_inertia_ + value;
  return true;
}

void MujocoPlantEngine::apply_forces(const SeaState& s) noexcept {
  mjData& d = *data_;
  mju_zero(d.qfrc_applied, model_->nv);
  double tau_link = -load_.torque_at(s.theta_h, s.omega_h) - explicit_link_friction_ * s.omega_h;
  if (!is_finite(tau_link)) tau_link = 0.0;
  binding_.add_torques(d.qfrc_applied, motor_torque_, tau_link);
}

void MujocoPlantEngine::reset(const SeaState& state, const LinkLoad& initial_load) noexcept {
  mjModel& m = *model_;
  mjData& d = *data_;
  mj_resetData(&m, &d);
  binding_.set_state(d, state);
  motor_torque_ = 0.0;
  load_ = initial_load;
  set_human_inertia(initial_load.inertia);
  // The mass matrix must be rebuilt whatever inertia was applied before.
  position_stage_valid_ = false;
  finish();
}

void MujocoPlantEngine::advance(double motor_torque, double t_start, double period, int substeps,
                                LinkLoadSource& source) noexcept {
  mjModel& m = *model_;
  mjData& d = *data_;
  const int n = substeps > 0 ? substeps : 1;
  const double h = period / n;
  if (is_finite(h) && h > 0.0) m.opt.timestep = h;
  motor_torque_ = clamp_symmetric(motor_torque, torque_limit_);

  for (int i = 0; i < n; ++i) {
    const SeaState s = binding_.state(d);
    load_ = source.load(t_start + i * h, s);
    const bool inertia_changed = set_human_inertia(load_.inertia);
    apply_forces(s);
    if (use_step1_step2_) {
      // The position and velocity stages of this state are still valid from finish() unless
      // the human inertia changed the mass matrix.
      if (!position_stage_valid_ || inertia_changed) mj_step1(&m, &d);
      mj_step2(&m, &d);
    } else {
      mj_step(&m, &d);
    }
    position_stage_valid_ = false;
  }
  finish();
}

void MujocoPlantEngine::finish() noexcept {
  mjModel& m = *model_;
  mjData& d = *data_;
  state_ = binding_.state(d);
  // Outputs at the end state under the last torque and load, as the builtin plant reports them.
  apply_forces(state_);
  if (use_step1_step2_) {
    mj_step1(&m, &d);
    mj_forwardSkip(&m, &d, mjSTAGE_VEL, 1);
    position_stage_valid_ = true;
  } else {
    mj_forward(&m, &d);
  }
  link_acceleration_ = binding_.link_motor_gain() * d.qacc[binding_.motor_dof] +
                       binding_.link_sign * d.qacc[binding_.link_dof];
  spring_torque_ =
      binding_.spring_torque(m, state_) + extra_spring_damping_ * (state_.omega_m - state_.omega_h);
  contact_torque_ = compute_contact_torque();
}

double MujocoPlantEngine::compute_contact_torque() const noexcept {
  if (!contact_enabled_ || binding_.obstacle_geom < 0) return 0.0;
  const mjModel& m = *model_;
  const mjData& d = *data_;
  const bool pyramidal = m.opt.cone == mjCONE_PYRAMIDAL;
  double generalised = 0.0;  // on the link dof
  for (int i = 0; i < d.ncon; ++i) {
    const mjContact& c = d.contact[i];
    const int other = c.geom1 == binding_.obstacle_geom   ? c.geom2
                      : c.geom2 == binding_.obstacle_geom ? c.geom1
                                                          : -1;
    if (other < 0 || !geom_on_link_[static_cast<std::size_t>(other)] || c.efc_address < 0) {
      continue;
    }
    const int rows = c.dim == 1 ? 1 : (pyramidal ? 2 * (c.dim - 1) : c.dim);
    for (int r = c.efc_address; r < c.efc_address + rows; ++r) {
      generalised += d.efc_force[r] * d.efc_J[r * m.nv + binding_.link_dof];
    }
  }
  // Torque along theta_h with theta_m held is s Q_l; tau_load's sign is the opposite.
  return -binding_.link_sign * generalised;
}

double MujocoPlantEngine::human_torque() const noexcept {
  return load_.torque_at(state_.theta_h, state_.omega_h) + load_.inertia * link_acceleration_;
}

int MujocoPlantEngine::warnings() const noexcept {
  int total = 0;
  for (const mjWarningStat& w : data_->warning) total += w.number;
  return total;
}

namespace {
std::unique_ptr<PlantEngine> make_mujoco_engine(const Scenario& scenario) {
  return std::make_unique<MujocoPlantEngine>(scenario);
}
}  // namespace

void register_mujoco_plant_engine() noexcept {
  register_plant_engine_factory(PlantEngineKind::kMujoco, &make_mujoco_engine);
}

std::unique_ptr<PlantEngine> make_plant_engine(const Scenario& scenario) {
  if (scenario.sim.engine == PlantEngineKind::kMujoco) {
    return std::make_unique<MujocoPlantEngine>(scenario);
  }
  return make_builtin_engine(scenario);
}

}  // namespace seaforce
