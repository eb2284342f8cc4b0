#pragma once
/// What ISM/ILA/ILAR and STW share: the integral surface (18) with its re-initialisation (20)
/// and the equivalent control (19), set up from a law's parameters (nominal, lambda1, lambda2,
/// reset_threshold, reinitialize, acceleration_feedforward). The laws differ only in the term
/// they add to tau_eq: g h(w) for the integral SMC, the super-twisting terms for STW.
///
///   IntegralSurfaceFeedback feedback;
///   feedback.configure(parameters, dt);              // resolves auto lambdas in `parameters`
///   const auto [w, tau_eq] = feedback.update(state.surface, in, measured, out);

#include "seaforce/control/controller.hpp"
#include "seaforce/control/integral_equivalent_control.hpp"
#include "seaforce/control/integral_sliding_surface.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

class IntegralSurfaceFeedback {
 public:
  struct Sample {
    double w = 0.0;       ///< the sliding variable [Nm/s]
    double tau_eq = 0.0;  ///< the equivalent control (19) [Nm]
  };

  /// Replaces NaN (auto) lambdas of p by their values (Appendix A) and configures the surface
  /// (ConfigError naming the field).
  template <class LawParameters>
  void configure(LawParameters& p, double dt) {
    const SurfaceGains gains = resolve_surface_gains(p.lambda1, p.lambda2, p.nominal);
    p.lambda1 = gains.lambda1;
    p.lambda2 = gains.lambda2;
    surface_.configure(gains, p.reset_threshold, p.reinitialize, dt);
    pd_ = equivalent_control_gains(gains, p.nominal);
    nominal_ = p.nominal;
    acceleration_feedforward_ = p.acceleration_feedforward;
  }

  /// One sample: advances the surface's state, sets out.w and, on Eq. (20), kStatusSurfaceReset.
  Sample update(IntegralSlidingSurface::State& state, const ControllerInput& in,
                const MeasuredSpringTorque& measured, ControllerOutput& out) const noexcept {
    const double e = measured.tau_s - in.tau_d;
    const double e_dot = measured.tau_s_dot - in.tau_d_dot;
    const IntegralSlidingSurface::Result result = surface_.update(state, e, e_dot, out.status);
    out.w = result.w;
    if (result.reinitialized) out.status.set(kStatusSurfaceReset);
    return {result.w,
            integral_equivalent_control(pd_, nominal_, in, e, e_dot, acceleration_feedforward_)};
  }

  /// k_p and k_d of Eq. (19).
  [[nodiscard]] const EquivalentControlGains& gains() const noexcept { return pd_; }

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.section("surface", surface_);
    v.section("pd", pd_);
    v.section("nominal", nominal_);
    v.field("acceleration_feedforward", acceleration_feedforward_, {"", {}, "Eq. (19)'s term"});
  }

 private:
  IntegralSlidingSurface surface_;
  EquivalentControlGains pd_;
  NominalModel nominal_;
  bool acceleration_feedforward_ = true;
};

}  // namespace seaforce
