#pragma once
/// First-order sliding-mode force control (SM, Table 2): the standard surface (12) with the
/// equivalent control (13)-(14) and a sign switching term, Eq. (5):
///   e = tau_s - tau_d,   w = e' + lambda e,
///   tau_eq = tau_s + Jm/k (tau_d'' - lambda e') + Jm theta_h''-hat
///          = e - Jm lambda / k e' + Jm/k tau_d'' + tau_d + Jm theta_h''-hat,        (14)
///   tau_m  = tau_eq - g sign(w).
/// tau_s and tau_s' are measured through the nominal stiffness (measure_spring_torque). Eq. (14)
/// is a PD with k_p = -1 (positive feedback): its gain margin is only Jm / (Jl + Jh) (Eq. (17)),
/// which is why SM with g = 0 goes unstable on a real plant (Section 5, ERRATA 12).
///
/// Parameters: nominal model, lambda1 (NaN = 2 sqrt(k/Jm), as in Appendix A), g, the
/// acceleration feed-forward switch and the torque limit.
///
///   SlidingModeController sm;
///   sm.configure({}, 1.0 / 3000.0);
///   ControllerOutput out = sm.update(input);

#include <optional>
#include <string>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/control/sliding_surface.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// The law of SlidingModeController (law_controller.hpp).
struct SlidingModeLaw {
  static constexpr bool kOutputsSlidingVariable = true;
  static constexpr bool kOutputsReferenceModelTorque = false;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "SlidingModeController";
  static constexpr const char* kSummary =
      "SM: standard surface (12), equivalent control (14), tau_m = tau_eq - g sign(w).";

  struct Parameters {
    NominalModel nominal;
    double lambda1 = kNaN;                 ///< [rad/s]; NaN = 2 sqrt(k/Jm)
    double switching_gain = 0.5;           ///< g [Nm] (Table 2)
    bool acceleration_feedforward = true;  ///< the + Jm theta_h''-hat term of Eq. (14)
    double torque_limit = 2.0;             ///< |tau_m| <= torque_limit [Nm]

    /// The fields a scenario file sets (controller.lambda1, ...): see law_fields.hpp.
    template <class V>
    void visit(V& v) {
      law_fields::visit_nominal_and_limit(v, *this);
      v.field("lambda1", lambda1, law_fields::kLambda1);
      v.field("switching_gain", switching_gain, law_fields::kSwitchingGain);
      v.field("acceleration_feedforward", acceleration_feedforward,
              law_fields::kAccelerationFeedforward);
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  /// SM has no dynamic state; these are the last update's values, for logs and tests.
  struct State {
    double w = 0.0;       ///< sliding variable [Nm/s]
    double tau_eq = 0.0;  ///< equivalent control [Nm]
    [[nodiscard]] bool finite() const noexcept { return is_finite(w); }

    template <class V>
    void visit(V& v) {
      v.field("w", w, law_fields::kSlidingVariable);
      v.field("tau_eq", tau_eq, law_fields::kEquivalentControl);
    }
  };

  /// Resolves lambda.
  Parameters configure(const Parameters& parameters, double dt);
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) that this law closes the force loop with.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  SlidingSurface surface;
  double jm_over_k = 0.0;

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.section("surface", surface);
    v.field("jm_over_k", jm_over_k, {"s^2", {}, "Jm / k"});
  }
};

class SlidingModeController final : public LawController<SlidingModeLaw> {
 public:
  using LawController::LawController;
};

}  // namespace seaforce
