#pragma once
/// The reference model of the adaptive controller, Eq. (26):
///   tau_r'' + lambda1 tau_r' + lambda2 tau_r = lambda2 r(t),
/// critically damped: lambda1 = 2 omega_n, lambda2 = omega_n^2, omega_n = 2 pi bandwidth.
///
/// Discretised exactly for r held over the sample (zero-order hold): with x = (tau_r - r, tau_r'),
///   x[n+1] = exp(A dt) x[n],   exp(A t) = e^{-omega_n t} [[1 + omega_n t, t],
///                                                          [-omega_n^2 t, 1 - omega_n t]],
/// so the discrete model is stable at any dt and settles on tau_r = r exactly. Its impulse
/// response omega_n^2 t e^{-omega_n t} is non-negative with unit area: |tau_r| never exceeds the
/// largest |r| seen (from rest), which bounds the state for a bounded r.

#include <string>

#include "seaforce/core/field_spec.hpp"

namespace seaforce {

class ReferenceModel {
 public:
  struct State {
    double tau_r = 0.0;      ///< [Nm]
    double tau_r_dot = 0.0;  ///< [Nm/s]

    template <class V>
    void visit(V& v) {
      v.field("tau_r", tau_r, {"Nm", {}, "reference-model torque tau_r of Eq. (26)"});
      v.field("tau_r_dot", tau_r_dot, {"Nm/s", {}, "its rate tau_r'"});
    }
  };
  struct Sample {
    double tau_r = 0.0;       ///< [Nm]
    double tau_r_dot = 0.0;   ///< [Nm/s]
    double tau_r_ddot = 0.0;  ///< from Eq. (26) with the current r [Nm/s^2]
  };

  /// bandwidth: omega_n / 2 pi [Hz] > 0; dt [s] > 0. Throws ConfigError naming the field.
  void configure(double bandwidth, double dt, const std::string& prefix = "controller.adaptive");

  /// The model's output at the current sample for the current input r [Nm].
  [[nodiscard]] Sample evaluate(const State& state, double r) const noexcept {
    return {state.tau_r, state.tau_r_dot,
            lambda2_ * (r - state.tau_r) - lambda1_ * state.tau_r_dot};
  }
  /// The state one sample later, r held constant over the sample.
  [[nodiscard]] State advance(const State& state, double r) const noexcept {
    const double x1 = state.tau_r - r;
    const double x2 = state.tau_r_dot;
    return {r + phi11_ * x1 + phi12_ * x2, phi21_ * x1 + phi22_ * x2};
  }

  [[nodiscard]] double lambda1() const noexcept { return lambda1_; }  ///< [rad/s]
  [[nodiscard]] double lambda2() const noexcept { return lambda2_; }  ///< [rad^2/s^2]

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.field("lambda1", lambda1_, {"rad/s", {}, "2 zeta omega_n"});
    v.field("lambda2", lambda2_, {"rad^2/s^2", {}, "omega_n^2"});
    v.field("phi11", phi11_, {"", {}, "transition matrix"});
    v.field("phi12", phi12_, {"s", {}, "transition matrix"});
    v.field("phi21", phi21_, {"1/s", {}, "transition matrix"});
    v.field("phi22", phi22_, {"", {}, "transition matrix"});
  }

 private:
  double lambda1_ = 0.0;
  double lambda2_ = 0.0;
  double phi11_ = 1.0, phi12_ = 0.0, phi21_ = 0.0, phi22_ = 1.0;
};

}  // namespace seaforce
