#include "seaforce/sim/simulated_sea.hpp"

#include <utility>

#include "seaforce/core/assert.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {

namespace {
const Scenario& validated(const Scenario& scenario) {
  scenario.validate_or_throw();
  return scenario;
}

std::unique_ptr<PlantEngine> builtin_or_throw(const Scenario& scenario) {
  if (scenario.sim.engine == PlantEngineKind::kMujoco) {
    // Registered by register_mujoco_plant_engine() of seaforce_mujoco (plant_engine_factory.hpp).
    if (const PlantEngineFactory factory = registered_plant_engine_factory(scenario.sim.engine)) {
      return factory(scenario);
    }
    throw ConfigError(
        "sim.engine = mujoco: no MuJoCo engine is registered in this program (link seaforce_mujoco "
        "and call register_mujoco_plant_engine(), or construct SimulatedSea(scenario, engine))");
  }
  return make_builtin_engine(scenario);
}
}  // namespace

std::unique_ptr<PlantEngine> make_builtin_engine(const Scenario& scenario) {
  return std::make_unique<BuiltinPlantEngine>(scenario.plant, scenario.contact,
                                              scenario.sim.integrator);
}

SimulatedSea::SimulatedSea(const Scenario& scenario)
    : SimulatedSea(validated(scenario), builtin_or_throw(scenario)) {}

SimulatedSea::SimulatedSea(const Scenario& scenario, std::unique_ptr<PlantEngine> engine)
    : scenario_(validated(scenario)),
      engine_(std::move(engine)),
      human_(scenario.human, scenario.sim.substep(), scenario.sim.seed),
      current_loop_(scenario.plant, scenario.controller.nominal().torque_constant),
      delay_(scenario.sensors.actuation_delay_samples),
      quantizer_(scenario.sensors.encoder_resolution_deg, scenario.sensors.encoder_reading),
      noise_(scenario.sensors.angle_noise, scenario.sim.seed),
      pulse_m_(quantizer_, scenario.sensors.pulse_timer_resolution, scenario.sensors.pulse_timeout),
      pulse_h_(quantizer_, scenario.sensors.pulse_timer_resolution, scenario.sensors.pulse_timeout),
      difference_m_(scenario.sensors.velocity_cutoff, scenario.sim.control_period()),
      difference_h_(scenario.sensors.velocity_cutoff, scenario.sim.control_period()),
      acceleration_(scenario.sensors.acceleration_cutoff, scenario.sim.control_period()),
      period_(scenario.sim.control_period()),
      substeps_(scenario.sim.plant_substeps),
      nominal_stiffness_(scenario.controller.nominal().spring_stiffness),
      use_pulse_timing_(scenario.sensors.velocity_estimator ==
                            VelocityEstimatorKind::kPulseTiming &&
                        quantizer_.enabled()),
      use_true_velocity_(scenario.sensors.velocity_estimator ==
                             VelocityEstimatorKind::kPulseTiming &&
                         !quantizer_.enabled()) {
  SEAFORCE_DEMAND(engine_ != nullptr, "SimulatedSea(scenario, engine) needs an engine");
  builtin_ = dynamic_cast<BuiltinPlantEngine*>(engine_.get());
  reset();
}

void SimulatedSea::reset() noexcept {
  const double rest = scenario_.human.rest_angle;
  const SeaState initial{rest, 0.0, rest, 0.0};
  steps_ = 0;
  time_ = 0.0;
  applied_ = 0.0;
  delivered_ = 0.0;
  human_.reset(initial);
  engine_->reset(initial, human_.current_load(0.0, initial));
  delay_.reset();
  noise_.reset();

  const double theta_m = quantizer_.quantize(initial.theta_m + noise_.sample());
  const double theta_h = quantizer_.quantize(initial.theta_h + noise_.sample());
  pulse_m_.reset(0.0, initial.theta_m);
  pulse_h_.reset(0.0, initial.theta_h);
  difference_m_.reset(theta_m);
  difference_h_.reset(theta_h);
  acceleration_.reset(0.0);
  measurement_ = {};
  measurement_.theta_m = theta_m;
  measurement_.theta_h = theta_h;
}

void SimulatedSea::step(double tau_command) noexcept {
  applied_ = delay_.push(tau_command);
  delivered_ = current_loop_.deliver(applied_);
  if (builtin_ != nullptr) {
    SubstepLoad load{*this};
    builtin_->advance_with(delivered_, time_, period_, substeps_, load);
  } else {
    engine_->advance(delivered_, time_, period_, substeps_, *this);
  }
  ++steps_;
  time_ = static_cast<double>(steps_) * period_;
  sample_sensors();
}

void SimulatedSea::sample_sensors() noexcept {
  const SeaState& s = true_state();
  const double theta_m = quantizer_.quantize(s.theta_m + noise_.sample());
  const double theta_h = quantizer_.quantize(s.theta_h + noise_.sample());
  double omega_m;
  double omega_h;
  if (use_pulse_timing_) {
    pulse_m_.feed(time_, s.theta_m);
    pulse_h_.feed(time_, s.theta_h);
    omega_m = pulse_m_.sample(time_);
    omega_h = pulse_h_.sample(time_);
  } else if (use_true_velocity_) {
    omega_m = s.omega_m;
    omega_h = s.omega_h;
  } else {
    omega_m = difference_m_.update(theta_m);
    omega_h = difference_h_.update(theta_h);
  }
  measurement_.theta_m = theta_m;
  measurement_.theta_h = theta_h;
  measurement_.omega_m = omega_m;
  measurement_.omega_h = omega_h;
  measurement_.alpha_h = acceleration_.update(omega_h);
}

}  // namespace seaforce
