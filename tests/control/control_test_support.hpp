#pragma once
#include <array>
/// Helpers shared by the control tests: inputs built from a desired spring torque state.

#include <cmath>
#include <random>

#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce::testing {

inline constexpr double kDt = 1.0 / 3000.0;

/// An input whose measured spring torque is tau_s and rate tau_s_dot (link at rest at 0).
inline ControllerInput input_with_spring_torque(double tau_s, double tau_s_dot, double k,
                                                double tau_d = 0.0, double tau_d_dot = 0.0,
                                                double tau_d_ddot = 0.0, double alpha_h = 0.0) {
  ControllerInput in;
  in.tau_d = tau_d;
  in.tau_d_dot = tau_d_dot;
  in.tau_d_ddot = tau_d_ddot;
  in.theta_m = tau_s / k;
  in.theta_h = 0.0;
  in.omega_m = tau_s_dot / k;
  in.omega_h = 0.0;
  in.alpha_h = alpha_h;
  return in;
}

/// Every registered controller kind.
inline constexpr auto kAllKinds = [] {
  std::array<ControllerKind, kControllerRegistry.size()> kinds{};
  for (std::size_t i = 0; i < kinds.size(); ++i) kinds[i] = kControllerRegistry[i].kind;
  return kinds;
}();

/// The kind's preset.
inline ControllerConfig config_of(ControllerKind kind) { return ControllerConfig(kind); }

/// Physically plausible random inputs: a 0.2-1 Nm task, angles of a few tenths of a radian.
class PlausibleInputs {
 public:
  explicit PlausibleInputs(unsigned seed) : rng_(seed) {}
  ControllerInput next() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ControllerInput in;
    in.tau_d = u(rng_);
    in.tau_d_dot = 30.0 * u(rng_);
    in.tau_d_ddot = 800.0 * u(rng_);
    in.theta_h = 0.5 * u(rng_);
    in.theta_m = in.theta_h + 1.0 * u(rng_);
    in.omega_h = 20.0 * u(rng_);
    in.omega_m = in.omega_h + 30.0 * u(rng_);
    in.alpha_h = 2000.0 * u(rng_);
    return in;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace seaforce::testing
