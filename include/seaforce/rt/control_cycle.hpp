#pragma once
/// One period of the real-time loop, read -> supervise -> update -> supervise -> write, apart
/// from any thread or timer so that tests can drive it period by period (lock-step with an
/// in-process drive) and the Runner can drive it from its real-time thread.
///
///   1. take a newly published controller, if any (TripleBuffer::fetch: the period boundary)
///   2. hardware read()            -> SafetySupervisor::check_input()
///   3. reference tau_d(t), link acceleration estimate (filtered finite difference)
///   4. controller update(), only while the supervisor is active and the sample is fresh (reset
///      on activation): a controller is never run on a held measurement
///   5. SafetySupervisor::check_output() -> enable/disable -> hardware write()
///
/// The spring torque tau_s, the tracking error and the current-mode conversion use the nominal
/// model of the controller in use (its slot's configuration), so that a retune of
/// controller.nominal.* moves them with it.
///
/// step() is noexcept and allocation-free: the controller lives in the triple buffer's front
/// slot and is used in place.

#include <cmath>
#include <cstdint>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/controller_config.hpp"
#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/periodic_timer.hpp"
#include "seaforce/rt/safety_supervisor.hpp"
#include "seaforce/rt/trace_record.hpp"
#include "seaforce/rt/triple_buffer.hpp"
#include "seaforce/sim/link_acceleration_estimator.hpp"
#include "seaforce/sim/reference.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::rt {

/// A controller with the configuration it was built from, as handed over to the loop.
template <RealtimeController C>
struct ControllerSlot {
  ControllerConfig config;
  C controller;
  std::uint64_t version = 0;  ///< 0 for the initial controller, then +1 per publication
};

/// Tracking and activity figures accumulated by the cycle.
struct CycleCounters {
  std::uint64_t cycles = 0;
  std::uint64_t active_cycles = 0;         ///< periods in which the controller ran
  std::uint64_t parameter_updates = 0;     ///< controllers taken from the hand-over
  double sum_squared_error = 0.0;          ///< sum of (tau_s - tau_d)^2 while active [Nm^2]
  double max_abs_error = 0.0;              ///< max |tau_s - tau_d| while active [Nm]
  std::uint64_t stale_zero_periods = 0;    ///< active periods without a fresh sample: zero torque
  std::uint64_t fault_periods = 0;         ///< periods in kFault
  std::uint64_t fault_torque_periods = 0;  ///< of those, periods with a non-zero torque command
  double fault_max_abs_torque = 0.0;       ///< max |torque command| in kFault [Nm]
};

template <RealtimeController C>
class ControlCycle {
 public:
  /// Not real-time (validates the reference and the estimator: ConfigError).
  ControlCycle(ActuatorInterface& hardware, SafetySupervisor& supervisor,
               TripleBuffer<ControllerSlot<C>>& controllers, const Scenario& scenario,
               CommandMode mode = CommandMode::kTorque)
      : hardware_(hardware),
        supervisor_(supervisor),
        controllers_(controllers),
        reference_(scenario.reference, scenario.sim.duration),
        acceleration_(scenario.sensors.acceleration_cutoff, scenario.sim.control_period()),
        period_(scenario.sim.control_period()),
        mode_(mode) {}

  TraceRecord step(const CycleTiming& timing) noexcept {
    if (controllers_.fetch()) {
      controllers_.front().controller.reset();
      ++counters_.parameter_updates;
    }
    ControllerSlot<C>& slot = controllers_.front();

    SensorSample sample;
    const ReadStatus status = hardware_.read(sample);
    const SupervisedMeasurement& m = supervisor_.check_input(status, sample, timing);

    const double t = static_cast<double>(counters_.cycles) * period_;
    const ReferenceSample r = reference_.sample(t);
    // A held measurement holds the acceleration estimate too: a zero finite difference across a
    // missing sample is not a measurement.
    const double alpha_h = m.fresh ? acceleration_.update(m.omega_h) : acceleration_.acceleration();
    const ControllerInput input{r.tau_d,   r.tau_d_dot, r.tau_d_ddot, m.theta_m,
                                m.theta_h, m.omega_m,   m.omega_h,    alpha_h};

    const double nominal_stiffness = slot.config.nominal().spring_stiffness;
    const double tau_s = nominal_stiffness * (m.theta_m - m.theta_h);
    ControllerOutput output;
    output.tau_m = 0.0;
    std::int64_t update_ns = -1;
    if (supervisor_.just_activated()) slot.controller.reset();
    if (supervisor_.controller_active() && m.fresh) {
      const std::int64_t begin = monotonic_now_ns();
      output = slot.controller.update(input);
      update_ns = monotonic_now_ns() - begin;
    }

    const SupervisedCommand command =
        supervisor_.check_output(output, update_ns >= 0 ? tau_s - r.tau_d : kNaN);
    if (command.enable != hardware_.enabled()) {
      if (command.enable) {
        hardware_.enable();
      } else {
        hardware_.disable();
      }
    }
    const double setpoint = mode_ == CommandMode::kCurrent
                                ? command.torque / slot.config.nominal().torque_constant
                                : command.torque;
    hardware_.write({mode_, setpoint});

    if (supervisor_.state() == SupervisorState::kFault) {
      ++counters_.fault_periods;
      if (command.torque != 0.0) ++counters_.fault_torque_periods;
      if (std::abs(command.torque) > counters_.fault_max_abs_torque) {
        counters_.fault_max_abs_torque = std::abs(command.torque);
      }
    } else if (supervisor_.controller_active() && !m.fresh) {
      ++counters_.stale_zero_periods;
    }
    if (update_ns >= 0) {
      const double error = tau_s - r.tau_d;
      ++counters_.active_cycles;
      counters_.sum_squared_error += error * error;
      if (std::abs(error) > counters_.max_abs_error) counters_.max_abs_error = std::abs(error);
    }

    TraceRecord record;
    record.cycle = counters_.cycles;
    record.time = t;
    record.lateness_ns = timing.lateness_ns;
    record.update_ns = update_ns;
    record.tau_d = r.tau_d;
    record.tau_s = tau_s;
    record.theta_m = m.theta_m;
    record.theta_h = m.theta_h;
    record.omega_m = m.omega_m;
    record.omega_h = m.omega_h;
    record.alpha_h = alpha_h;
    record.tau_command = command.torque;
    record.w = output.w;
    record.conditions = supervisor_.conditions().bits();
    record.latched = supervisor_.latched().bits();
    record.controller_status = output.status.flags;
    record.state = static_cast<std::uint8_t>(supervisor_.state());
    record.fresh = m.fresh ? 1 : 0;
    record.parameter_version = slot.version;
    ++counters_.cycles;
    return record;
  }

  /// The last period of a run: power stage off, zero setpoint.
  void finish() noexcept {
    supervisor_.request_disable();
    hardware_.disable();
    hardware_.write({mode_, 0.0});
  }

  [[nodiscard]] const CycleCounters& counters() const noexcept { return counters_; }

 private:
  ActuatorInterface& hardware_;
  SafetySupervisor& supervisor_;
  TripleBuffer<ControllerSlot<C>>& controllers_;
  ReferenceGenerator reference_;
  LinkAccelerationEstimator acceleration_;
  double period_;
  CommandMode mode_;
  CycleCounters counters_;
};

}  // namespace seaforce::rt
