#pragma once
/// The physics behind SimulatedSea: seaforce's own plant (BuiltinPlantEngine) or another engine
/// (MuJoCo, seaforce_mujoco) that stands in for it.
///
/// One advance() is one control period: the delivered motor torque is held, the period is cut
/// into `substeps` equal sub-steps, and at the start of every sub-step the engine asks the
/// LinkLoadSource for the human's load on the link given the current true state (the simulator
/// also reads the true angles there, for the encoder edge timing). A virtual call per period and
/// one per sub-step cost a few ns against the ~40 ns budget of a sub-step, and let an engine from
/// another library plug in without templates. All calls after construction are real-time safe.

#include "seaforce/model/link_load.hpp"
#include "seaforce/model/plant_integration.hpp"
#include "seaforce/model/sea_state.hpp"

namespace seaforce {

/// Produces the human's (or any external) load for one sub-step. Called once per sub-step, in
/// time order, with the time and the true state at the start of the sub-step.
class LinkLoadSource {
 public:
  virtual LinkLoad load(double t, const SeaState& state) noexcept = 0;

 protected:
  ~LinkLoadSource() = default;
};

class PlantEngine {
 public:
  virtual ~PlantEngine() = default;

  /// Sets the true state. `initial_load` is the human's load at that instant, used only to
  /// report human_torque() before the first advance().
  virtual void reset(const SeaState& state, const LinkLoad& initial_load) noexcept = 0;

  /// Advances from t_start by `period` [s] in `substeps` sub-steps with motor_torque [Nm]
  /// (already through the current loop and its saturation) held.
  virtual void advance(double motor_torque, double t_start, double period, int substeps,
                       LinkLoadSource& load) noexcept = 0;

  /// True state at the end of the last advance().
  [[nodiscard]] virtual const SeaState& state() const noexcept = 0;
  /// True spring torque, including spring damping [Nm].
  [[nodiscard]] virtual double spring_torque() const noexcept = 0;
  /// Torque of the environment contact on the link, with tau_load's sign (it opposes a positive
  /// spring torque when the link is pushed back towards negative angles) [Nm].
  [[nodiscard]] virtual double contact_torque() const noexcept = 0;
  /// Torque of the human on the link including the inertial term J theta_h'' (the
  /// tau_human of human_parameters.hpp) [Nm].
  [[nodiscard]] virtual double human_torque() const noexcept = 0;
  /// True link acceleration [rad/s^2].
  [[nodiscard]] virtual double link_acceleration() const noexcept = 0;
};

}  // namespace seaforce
