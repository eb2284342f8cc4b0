#pragma once
/// Small controllers for the simulator's tests: any type satisfying the Controller concept.

#include "seaforce/control/controller.hpp"

namespace seaforce::testing {

/// tau_m = tau_d + P (tau_d - tau_s_meas) + D (tau_d' - tau_s'_meas), clamped.
class TestPdController {
 public:
  struct Parameters {
    double p_gain = 1.0;             ///< [-]
    double d_gain = 0.02;            ///< [s]
    double spring_stiffness = 1.04;  ///< nominal k [Nm/rad]
    double torque_limit = 2.0;       ///< [Nm]
  };
  struct State {
    unsigned updates = 0;
  };

  void configure(const Parameters& p, double) { p_ = p; }
  void reset() noexcept { state_ = {}; }
  ControllerOutput update(const ControllerInput& in) noexcept {
    ++state_.updates;
    ControllerOutput out;
    if (!input_is_finite(in)) {
      out.status.set(kStatusInvalidInput);
      return out;
    }
    const MeasuredSpringTorque m = measure_spring_torque(in, p_.spring_stiffness);
    const double raw =
        in.tau_d + p_.p_gain * (in.tau_d - m.tau_s) + p_.d_gain * (in.tau_d_dot - m.tau_s_dot);
    out.tau_m = finalize_torque(raw, p_.torque_limit, out.status);
    return out;
  }
  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Parameters& parameters() const noexcept { return p_; }

 private:
  Parameters p_;
  State state_;
};
static_assert(Controller<TestPdController>);

}  // namespace seaforce::testing
