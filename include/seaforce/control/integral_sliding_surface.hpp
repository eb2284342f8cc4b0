#pragma once
/// Integral sliding surface, Eq. (18), with the re-initialisation of Eq. (20):
///   w = e' + lambda1 e + lambda2 I,   I = \int_{t0}^{t} e dt,
///   I := -(e' + lambda1 e) / lambda2   whenever |w| > w_th and at the first update after reset.
/// Setting I that way puts the state on w = 0, so the error follows e'' + lambda1 e' + lambda2 e =
/// 0 from that instant on: no reaching phase after a start, a failure or a reference jump.
///
/// Discretisation: w is evaluated with the integral of the previous samples, then the integral is
/// advanced by the forward Euler rule, I += e dt. The integral is bounded by kIntegralLimit, a
/// numerical safety bound only (it keeps lambda2 I finite); it is far above any legitimate value
/// so that Eq. (20) can zero w even for an absurd error (1e6 Nm needs |I| ~ 4e4 Nm s).
///
///   IntegralSlidingSurface surface;
///   surface.configure({lambda1, lambda2}, 30.0, true, 1.0 / 3000.0);
///   IntegralSlidingSurface::State s;
///   auto r = surface.update(s, e, e_dot, status);   // r.w, r.reinitialized

#include <string>

#include "seaforce/control/bounded_state.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/core/field_spec.hpp"

namespace seaforce {

class IntegralSlidingSurface {
 public:
  /// |I| <= this [Nm s]
  static constexpr double kIntegralLimit = 1.0e9;

  struct State {
    double integral = 0.0;     ///< I [Nm s]
    bool initialized = false;  ///< false until the first update after a reset

    template <class V>
    void visit(V& v) {
      v.field("integral", integral, {"Nm s", {}, "the integral I of Eq. (18)"});
      v.field("initialized", initialized, {"", {}, "false until the first update after a reset"});
    }
  };
  struct Result {
    double w = 0.0;              ///< the surface after any re-initialisation [Nm/s]
    bool reinitialized = false;  ///< Eq. (20) was applied in this update
  };

  /// gains: lambda1 [rad/s], lambda2 [rad^2/s^2] > 0; reset_threshold: w_th [Nm/s] > 0;
  /// reinitialize: apply Eq. (20); dt [s] > 0. Throws ConfigError naming "<prefix>.<field>".
  void configure(const SurfaceGains& gains, double reset_threshold, bool reinitialize, double dt,
                 const std::string& prefix = "controller");

  /// Evaluates w for this sample, re-initialises if needed and advances state.integral.
  /// A non-finite or out-of-bound integral is not stored (kStatusStateClamped).
  Result update(State& state, double e, double e_dot, ControllerStatus& status) const noexcept {
    const double proportional_part = e_dot + gains_.lambda1 * e;
    Result result;
    result.w = proportional_part + gains_.lambda2 * state.integral;
    const bool far_from_surface = !(result.w <= reset_threshold_ && result.w >= -reset_threshold_);
    if (reinitialize_ && (!state.initialized || far_from_surface)) {
      // Eq. (20): the integral that puts the state back on w = 0.
      state.integral = commit_bounded(state.integral, -proportional_part * inverse_lambda2_,
                                      kIntegralLimit, status);
      result.w = proportional_part + gains_.lambda2 * state.integral;
      result.reinitialized = true;
    }
    state.initialized = true;
    state.integral =
        commit_bounded(state.integral, state.integral + e * dt_, kIntegralLimit, status);
    return result;
  }

  [[nodiscard]] const SurfaceGains& gains() const noexcept { return gains_; }
  [[nodiscard]] double reset_threshold() const noexcept { return reset_threshold_; }

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.section("gains", gains_);
    v.field("inverse_lambda2", inverse_lambda2_, {"s^2/rad^2", {}, "1 / lambda2"});
    v.field("reset_threshold", reset_threshold_, {"Nm/s", {}, "w_th"});
    v.field("reinitialize", reinitialize_, {"", {}, "Eq. (20) on"});
    v.field("dt", dt_, {"s", {}, "control period"});
  }

 private:
  SurfaceGains gains_{100.0, 2500.0};
  double inverse_lambda2_ = 1.0 / 2500.0;
  double reset_threshold_ = 30.0;
  bool reinitialize_ = true;
  double dt_ = 1.0 / 3000.0;
};

}  // namespace seaforce
