#pragma once
/// The simulated actuator as a controller sees it: plant engine (Eq. (8) with friction, or
/// MuJoCo), human, contact, encoders, velocity and acceleration estimation, noise and the
/// actuation delay, advanced one control period per step().
///
///   step(tau_command):  delay line (N periods) -> current loop i = tau / kt_nominal,
///                       kt_true i, saturation -> plant sub-steps with the human's load ->
///                       sensors sampled at the new instant
///   measure():          encoder angles floor-quantised (after optional Gaussian noise),
///                       velocity by pulse timing (edges from the true angle at every sub-step)
///                       or finite difference, link acceleration by filtered finite difference
///
/// With encoder_resolution_deg = 0 there are no edges: the pulse-timing estimator then returns
/// the true velocity, the limit of an infinitely fine encoder. A run starts at rest with both
/// angles at human.rest_angle (no spring twist, no human torque).
///
///   SimulatedSea sea(scenario);                  // validates, allocates everything
///   ControllerInput in = sea.measure();          // real-time safe
///   sea.step(tau_m);                             // real-time safe, no allocation
///
/// Also the `sim` hardware backend of the real-time runner: every call after construction is
/// real-time safe, so it can be stepped by any loop.

#include <cstddef>
#include <memory>

#include "seaforce/control/controller.hpp"
#include "seaforce/model/builtin_plant_engine.hpp"
#include "seaforce/model/current_loop.hpp"
#include "seaforce/model/human_model.hpp"
#include "seaforce/model/plant_engine.hpp"
#include "seaforce/sim/actuation_delay.hpp"
#include "seaforce/sim/angle_noise.hpp"
#include "seaforce/sim/encoder_quantizer.hpp"
#include "seaforce/sim/finite_difference_velocity_estimator.hpp"
#include "seaforce/sim/link_acceleration_estimator.hpp"
#include "seaforce/sim/plant_engine_factory.hpp"
#include "seaforce/sim/pulse_timing_velocity_estimator.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// seaforce's own plant for a scenario (SeaPlant + unilateral contact). Throws ConfigError.
[[nodiscard]] std::unique_ptr<PlantEngine> make_builtin_engine(const Scenario& scenario);

class SimulatedSea final : private LinkLoadSource {
 public:
  /// The engine of scenario.sim.engine: the builtin one, or the factory registered for mujoco
  /// (plant_engine_factory.hpp; register_mujoco_plant_engine()), else ConfigError.
  explicit SimulatedSea(const Scenario& scenario);
  /// Any engine (non-null) for the scenario's plant and contact.
  SimulatedSea(const Scenario& scenario, std::unique_ptr<PlantEngine> engine);

  SimulatedSea(SimulatedSea&&) noexcept = default;
  SimulatedSea& operator=(SimulatedSea&&) noexcept = default;
  SimulatedSea(const SimulatedSea&) = delete;
  SimulatedSea& operator=(const SimulatedSea&) = delete;
  ~SimulatedSea() = default;

  /// Back to t = 0 at rest; random streams re-seeded, so a reset run repeats bit for bit.
  void reset() noexcept;

  /// The sensor outputs at time(); reference fields are left 0.
  [[nodiscard]] ControllerInput measure() const noexcept { return measurement_; }

  /// One control period with this command [Nm].
  void step(double tau_command) noexcept;

  [[nodiscard]] double time() const noexcept { return time_; }
  /// Control periods since reset().
  [[nodiscard]] std::size_t steps() const noexcept { return steps_; }
  [[nodiscard]] double period() const noexcept { return period_; }

  // The builtin engine's accessors are called directly (it is final): they inline into the
  // closed loop, which reads them every period.
  [[nodiscard]] const SeaState& true_state() const noexcept {
    return builtin_ != nullptr ? builtin_->state() : engine_->state();
  }
  /// True spring torque [Nm].
  [[nodiscard]] double spring_torque() const noexcept {
    return builtin_ != nullptr ? builtin_->spring_torque() : engine_->spring_torque();
  }
  /// k_nominal (theta_m_meas - theta_h_meas) [Nm]: what the controller can compute.
  [[nodiscard]] double measured_spring_torque() const noexcept {
    return nominal_stiffness_ * (measurement_.theta_m - measurement_.theta_h);
  }
  [[nodiscard]] double contact_torque() const noexcept {
    return builtin_ != nullptr ? builtin_->contact_torque() : engine_->contact_torque();
  }
  [[nodiscard]] double human_torque() const noexcept {
    return builtin_ != nullptr ? builtin_->human_torque() : engine_->human_torque();
  }
  [[nodiscard]] double link_acceleration() const noexcept { return engine_->link_acceleration(); }
  /// Torque the motor delivered over the last period [Nm].
  [[nodiscard]] double delivered_motor_torque() const noexcept { return delivered_; }
  /// The command that left the delay line in the last period [Nm].
  [[nodiscard]] double applied_command() const noexcept { return applied_; }

  [[nodiscard]] const Scenario& scenario() const noexcept { return scenario_; }
  [[nodiscard]] const HumanModel& human() const noexcept { return human_; }
  [[nodiscard]] const PlantEngine& engine() const noexcept { return *engine_; }

 private:
  /// Called by the engine at every sub-step: encoder edge timing, then the human's load.
  LinkLoad load(double t, const SeaState& s) noexcept final {
    // The first sub-step starts at the sample instant, whose angle sample_sensors() fed.
    if (use_pulse_timing_ && t != time_) {
      pulse_m_.feed(t, s.theta_m);
      pulse_h_.feed(t, s.theta_h);
    }
    return human_.load(t, s);
  }
  void sample_sensors() noexcept;

  /// The sub-step callback as a concrete type, for BuiltinPlantEngine::advance_with().
  struct SubstepLoad {
    SimulatedSea& sea;
    LinkLoad load(double t, const SeaState& s) noexcept { return sea.load(t, s); }
  };

  Scenario scenario_;
  std::unique_ptr<PlantEngine> engine_;
  BuiltinPlantEngine* builtin_ = nullptr;  // engine_ when it is the builtin one: no virtual calls
  HumanModel human_;
  CurrentLoop current_loop_;
  ActuationDelay delay_;
  EncoderQuantizer quantizer_;
  AngleNoise noise_;
  PulseTimingVelocityEstimator pulse_m_;
  PulseTimingVelocityEstimator pulse_h_;
  FiniteDifferenceVelocityEstimator difference_m_;
  FiniteDifferenceVelocityEstimator difference_h_;
  LinkAccelerationEstimator acceleration_;

  double period_;
  int substeps_;
  double nominal_stiffness_;
  bool use_pulse_timing_;
  bool use_true_velocity_;

  std::size_t steps_ = 0;
  double time_ = 0.0;
  double applied_ = 0.0;
  double delivered_ = 0.0;
  ControllerInput measurement_;
};

}  // namespace seaforce
