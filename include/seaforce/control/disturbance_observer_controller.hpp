#pragma once
/// Disturbance-observer (DOB) force control, the textbook scheme for SEAs:
///   e_p = tau_d - tau_s
///   tau_m = tau_d + Jm/k tau_d'' + P e_p + D e_p' - d-hat
/// - tau_d + Jm/k tau_d'' is the inverse of the nominal held-link plant
///   Jm/k tau_s'' + tau_s = tau_m + d of Eq. (10); d lumps what the nominal model leaves out:
///   motor friction, a torque-constant error and, with the link moving, Jm theta_h''.
/// - d-hat = Q(s) (tau_s + Jm/k tau_s'' - tau_m), Q(s) = w_q / (s + w_q), the first-order
///   Q-filter at observer_bandwidth. Q s never differentiates a measurement twice:
///   Jm/k tau_s' = Jm (omega_m - omega_h) comes from the measured velocities.
/// - tau_m in the observer is the previous command clipped to the torque limit (what the drive
///   was asked to apply), so a saturated command does not wind the estimate up; |d-hat| is
///   clipped to the torque limit as well.
/// With d-hat = d the error obeys Jm/k e'' + D e' + (1 + P) e = 0 whatever d is: the PD of
/// Eq. (17) with k_p = P and k_d = D, and observer_bandwidth = 0 gives that PD with no observer.
///
///   DisturbanceObserverController dob;        // P = 3, D = 0.1 s, Q at 20 Hz, 3 kHz
///   ControllerOutput out = dob.update(input);

#include <optional>
#include <string>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// The law of DisturbanceObserverController (law_controller.hpp).
struct DisturbanceObserverLaw {
  static constexpr bool kOutputsSlidingVariable = false;
  static constexpr bool kOutputsReferenceModelTorque = false;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "DisturbanceObserverController";
  static constexpr const char* kSummary =
      "DOB: tau_m = tau_d + Jm/k tau_d'' + P e + D e' - d-hat, d-hat a first-order Q-filter "
      "estimate of the lumped disturbance.";

  struct Parameters {
    NominalModel nominal;              ///< k and Jm: the plant inverse and the observer
    double p_gain = 3.0;               ///< P [-]
    double d_gain = 0.1;               ///< D [s]
    double observer_bandwidth = 20.0;  ///< cut-off of Q(s) [Hz]; 0 = no observer
    double torque_limit = 2.0;         ///< |tau_m| <= torque_limit [Nm]

    /// The fields a scenario file sets (controller.observer_bandwidth, ...).
    template <class V>
    void visit(V& v) {
      law_fields::visit_nominal_and_limit(v, *this);
      v.field("p_gain", p_gain, law_fields::kProportionalGain);
      v.field("d_gain", d_gain, law_fields::kDerivativeGain);
      v.field("observer_bandwidth", observer_bandwidth,
              {"Hz", closed(0.0, law_fields::kMaxFrequency),
               "cut-off of the disturbance observer's first-order Q-filter; 0 = no observer"});
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  struct State {
    double disturbance = 0.0;  ///< d-hat [Nm], |d-hat| <= torque_limit
    double momentum = 0.0;     ///< Jm/k tau_s' of the previous sample [Nm s]
    double command = 0.0;      ///< the previous command clipped to the torque limit [Nm]
    bool initialized = false;  ///< the observer starts on the first sample's momentum
    [[nodiscard]] bool finite() const noexcept {
      return is_finite(disturbance) && is_finite(momentum) && is_finite(command);
    }

    template <class V>
    void visit(V& v) {
      v.field("disturbance", disturbance,
              {"Nm", {}, "estimate d-hat of the lumped disturbance, |d-hat| <= torque_limit"});
      v.field("momentum", momentum, {"Nm s", {}, "Jm/k tau_s' of the previous sample"});
      v.field("command", command, {"Nm", {}, "previous command clipped to the torque limit"});
      v.field("initialized", initialized, {"", {}, "the observer has started on a sample"});
    }
  };

  Parameters configure(const Parameters& parameters, double dt);
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) the law closes the loop with once the observer has converged.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  double pole = 0.0;           ///< exp(-w_q dt), the discrete pole of Q
  double observer_gain = 0.0;  ///< w_q exp(-w_q dt), on the momentum increment [1/s]

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.field("pole", pole, {"", {}, "exp(-w_q dt)"});
    v.field("observer_gain", observer_gain, {"1/s", {}, "w_q exp(-w_q dt)"});
  }
};

class DisturbanceObserverController final : public LawController<DisturbanceObserverLaw> {
 public:
  using LawController::LawController;
};

}  // namespace seaforce
