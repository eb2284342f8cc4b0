#pragma once
/// Super-twisting force control (STW, Table 2) on the integral surface (18), with the equivalent
/// control (19) and the re-initialisation (20) of ISM:
///   w      = e' + lambda1 e + lambda2 \int e dt
///   tau_m  = tau_eq - alpha |w|^(1/2) sign(w) + z
///   z'     = -beta sign(w),   |z| <= z_max
/// In the sliding regime w' = (k/Jm)(tau_m - tau_eq) + eta, so the loop is the classical
/// super-twisting algorithm on w with gains (k/Jm) alpha and (k/Jm) beta, z acting as the
/// estimate of the unmatched residual -(Jm/k) eta. z is the "term with the discontinuous
/// derivative" whose amplitude Table 2 gives as 0.2 Nm: z_max. alpha and beta are not in the
/// paper (ERRATA 9): both are exposed, defaults and their tuning in docs/controllers.md.
///
/// Discretisation: z is advanced by forward Euler after the command is formed and clipped to
/// [-z_max, z_max] (that clip is the anti-windup). A re-initialisation of the surface leaves z
/// alone: z is the disturbance estimate, not part of the surface. |w| <= w_th after each update
/// keeps alpha |w|^(1/2) <= alpha sqrt(w_th), so the command stays bounded even for a huge error.
///
///   SuperTwistingController stw;
///   stw.configure({}, 1.0 / 3000.0);
///   ControllerOutput out = stw.update(input);

#include <optional>
#include <string>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/integral_sliding_surface.hpp"
#include "seaforce/control/integral_surface_feedback.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/control/surface_gains.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// The law of SuperTwistingController (law_controller.hpp).
struct SuperTwistingLaw {
  static constexpr bool kOutputsSlidingVariable = true;
  static constexpr bool kOutputsReferenceModelTorque = false;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "SuperTwistingController";
  static constexpr const char* kSummary =
      "STW on the integral surface: tau_m = tau_eq - alpha |w|^(1/2) sign(w) + z, z' = -beta "
      "sign(w), |z| <= z_max.";

  struct Parameters {
    NominalModel nominal;
    double lambda1 = kNaN;                 ///< [rad/s]; NaN = 2 sqrt(lambda2)
    double lambda2 = kNaN;                 ///< [rad^2/s^2]; NaN = k/Jm (k_p = 0)
    double proportional_gain = 0.13;       ///< alpha [Nm/(Nm/s)^(1/2)]
    double integral_gain = 20.0;           ///< beta [Nm/s]
    double integral_limit = 0.2;           ///< z_max [Nm] (Table 2)
    double reset_threshold = 30.0;         ///< w_th [Nm/s]
    bool reinitialize = true;              ///< Eq. (20)
    bool acceleration_feedforward = true;  ///< the + Jm theta_h''-hat term of Eq. (19)
    double torque_limit = 2.0;             ///< |tau_m| <= torque_limit [Nm]

    /// The fields a scenario file sets (controller.proportional_gain, ...).
    template <class V>
    void visit(V& v) {
      law_fields::visit_integral_surface(v, *this);
      v.field("proportional_gain", proportional_gain,
              {"Nm/(Nm/s)^0.5", closed(0.0, 100.0),
               "super-twisting alpha of u = -alpha |w|^(1/2) sign(w) + z"});
      v.field("integral_gain", integral_gain,
              {"Nm/s", closed(0.0, 1.0e6), "super-twisting beta of z' = -beta sign(w)"});
      v.field("integral_limit", integral_limit,
              {"Nm", closed(0.0, 100.0), "bound z_max on |z| (Table 2's 0.2 Nm)"});
      law_fields::visit_surface_reset(v, *this);
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  struct State {
    IntegralSlidingSurface::State surface;  ///< the integral of Eq. (18)
    double z = 0.0;                         ///< the integral term [Nm]
    double w = 0.0;                         ///< last sliding variable [Nm/s]
    double tau_eq = 0.0;                    ///< last equivalent control [Nm]
    [[nodiscard]] bool finite() const noexcept { return is_finite(w); }

    template <class V>
    void visit(V& v) {
      v.section("surface", surface);
      v.field("z", z, {"Nm", {}, "the super-twisting integral term z, |z| <= integral_limit"});
      v.field("w", w, law_fields::kSlidingVariable);
      v.field("tau_eq", tau_eq, law_fields::kEquivalentControl);
    }
  };

  /// Resolves lambda1 and lambda2.
  Parameters configure(const Parameters& parameters, double dt);
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) that this law closes the force loop with.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  IntegralSurfaceFeedback feedback;
  double dt = kDefaultControlPeriod;

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.section("feedback", feedback);
    v.field("dt", dt, {"s", {}, "control period"});
  }
};

class SuperTwistingController final : public LawController<SuperTwistingLaw> {
 public:
  using LawController::LawController;
  [[nodiscard]] const EquivalentControlGains& equivalent_control_gains() const noexcept {
    return law().feedback.gains();
  }
};

}  // namespace seaforce
