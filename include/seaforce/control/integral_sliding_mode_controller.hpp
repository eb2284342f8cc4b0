#pragma once
/// Integral sliding-mode force control: ISM, ILA and ILAR of Table 2.
///   e = tau_s - tau_d,   w = e' + lambda1 e + lambda2 \int e dt                         (18)
///   tau_eq = -k_p e - k_d e' + Jm/k tau_d'' + tau_d + Jm theta_h''-hat                  (19)
///   k_p = Jm/k lambda2 - 1,  k_d = Jm/k lambda1
///   tau_m  = tau_eq - g h(w)
/// with the boundary function h chosen by `boundary`:
///   kSign            h = sign(w)                                              ISM  (5)
///   kLinear          h = sat(w / Phi)                                         ILA  (7)
///   kLinearResonator h = sat(w / Phi) + k_r r,  r = R(s) [Phi sat(w / Phi)]   ILAR (21)-(22)
/// The + Jm theta_h''-hat sign of (19) is right: it cancels the - Jm theta_h'' of the plant
/// (ERRATA 1). The integral is re-initialised by Eq. (20) when |w| > w_th and at the first update.
///
/// ILAR outside the boundary. Inside |w| <= Phi the law is exactly Eq. (21). Eq. (21) says
/// nothing about the resonator's state while |w| > Phi; here the resonator is always driven by
/// the clipped surface Phi sat(w/Phi) and its output is always added. So the resonator state is
/// bounded (its input never exceeds Phi, R is stable with unit DC gain), it evolves continuously
/// (never reset, never frozen), and the command is continuous in w across |w| = Phi (dropping the
/// resonator term outside would make tau_m jump by g k_r r at every crossing). Outside, the
/// switching effort g sat(w/Phi) = g sign(w) is still there in full; the resonator only adds
/// its bounded, slowly varying compensation. The command's switching part is bounded by
/// g (1 + k_r Phi ||R||_1), ||R||_1 the L1 norm of R's impulse response: 1 for psi >= 1, 1.003
/// for psi = 0.9, 1.10 for psi = 0.7.
///
/// Parameters: nominal model, boundary kind, lambda1/lambda2 (NaN = Appendix A: k_p = 0,
/// critically damped), g, Phi, w_th, the resonator (omega_r, psi, k_r), torque limit.
///
///   IntegralSlidingModeController ilar;
///   IntegralSlidingModeController::Parameters p;
///   p.boundary = BoundaryKind::kLinearResonator;
///   ilar.configure(p, 1.0 / 3000.0);
///   ControllerOutput out = ilar.update(input);

#include <optional>
#include <string>

#include "seaforce/control/boundary_function.hpp"
#include "seaforce/control/controller.hpp"
#include "seaforce/control/integral_sliding_surface.hpp"
#include "seaforce/control/integral_surface_feedback.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/control/resonator.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// The law of IntegralSlidingModeController (law_controller.hpp).
struct IntegralSlidingModeLaw {
  static constexpr bool kOutputsSlidingVariable = true;
  static constexpr bool kOutputsReferenceModelTorque = false;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "IntegralSlidingModeController";
  static constexpr const char* kSummary =
      "ISM, ILA and ILAR: integral surface (18), equivalent control (19), tau_m = tau_eq - g h(w), "
      "re-initialisation (20).";

  struct Parameters {
    NominalModel nominal;
    BoundaryKind boundary = BoundaryKind::kSign;
    double lambda1 = kNaN;                 ///< [rad/s]; NaN = 2 sqrt(lambda2)
    double lambda2 = kNaN;                 ///< [rad^2/s^2]; NaN = k/Jm (k_p = 0)
    double switching_gain = 0.5;           ///< g [Nm] (Table 2)
    double boundary_layer = 20.0;          ///< Phi [Nm/s] (ILA, ILAR)
    double reset_threshold = 30.0;         ///< w_th [Nm/s]
    bool reinitialize = true;              ///< Eq. (20)
    bool acceleration_feedforward = true;  ///< the + Jm theta_h''-hat term of Eq. (19)
    double torque_limit = 2.0;             ///< |tau_m| <= torque_limit [Nm]
    ResonatorConfig resonator;             ///< omega_r, psi, k_r (ILAR only)

    /// The field a kind's preset sets and a scenario file does not.
    template <class V>
    void visit_preset(V& v) {
      v.field("boundary", boundary,
              {"", {}, "SIGN (ism), LINEAR (ila), LINEAR_RESONATOR (ilar): set by the kind"});
    }

    /// The fields a scenario file sets. The boundary is the controller kind's (ism, ila, ilar),
    /// not a field; a field the boundary does not use is not declared, so that setting it is an
    /// error: Phi for sign(w) (ISM), the resonator for all but ILAR.
    template <class V>
    void visit(V& v) {
      law_fields::visit_integral_surface(v, *this);
      v.field("switching_gain", switching_gain, law_fields::kSwitchingGain);
      if (boundary != BoundaryKind::kSign) {
        v.field("boundary_layer", boundary_layer, law_fields::kBoundaryLayer);
      }
      law_fields::visit_surface_reset(v, *this);
      if (boundary == BoundaryKind::kLinearResonator) v.section("resonator", resonator);
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  struct State {
    IntegralSlidingSurface::State surface;  ///< the integral of Eq. (18)
    Resonator::State resonator;             ///< ILAR only
    double resonator_output = 0.0;          ///< r [Nm/s] (ILAR only)
    double w = 0.0;                         ///< last sliding variable [Nm/s]
    double tau_eq = 0.0;                    ///< last equivalent control [Nm]
    [[nodiscard]] bool finite() const noexcept {
      return is_finite(w) && is_finite(resonator_output);
    }

    template <class V>
    void visit(V& v) {
      v.section("surface", surface);
      v.section("resonator", resonator);
      v.field("resonator_output", resonator_output,
              {"Nm/s", {}, "resonator output r of Eq. (21) (ILAR only)"});
      v.field("w", w, law_fields::kSlidingVariable);
      v.field("tau_eq", tau_eq, law_fields::kEquivalentControl);
    }
  };

  /// Resolves the lambdas, discretises the resonator.
  Parameters configure(const Parameters& parameters, double dt);
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) that this law closes the force loop with.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  IntegralSurfaceFeedback feedback;
  LinearBoundary linear;
  Resonator resonator;

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.section("feedback", feedback);
    v.section("linear", linear);
    v.section("resonator", resonator);
  }
};

/// parameters() are the parameters as configured, with the lambdas resolved.
class IntegralSlidingModeController final : public LawController<IntegralSlidingModeLaw> {
 public:
  using LawController::LawController;
  [[nodiscard]] const EquivalentControlGains& equivalent_control_gains() const noexcept {
    return law().feedback.gains();
  }
  [[nodiscard]] const Resonator& resonator() const noexcept { return law().resonator; }
};

}  // namespace seaforce
