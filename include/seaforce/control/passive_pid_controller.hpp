#pragma once
/// Passive PID / PD force control (Section 5, the controller of [36]):
///   e_p = tau_d - tau_s
///   tau_m = f tau_d + P e_p + D LP(s) e_p' + I / (s + 2 pi f_ro) e_p
/// - e_p' = tau_d' - k (omega_m - omega_h) comes from the measured velocities (no numerical
///   differentiation), optionally through the first-order low-pass LP at derivative_cutoff.
/// - The integral is rolled off at f_ro (a leaky integrator): a pure integrator breaks the
///   passivity of the SEA force loop (ERRATA 7). f_ro = 0 gives the pure integrator anyway.
/// - Anti-windup: |I x| <= torque_limit, x the integrator state.
/// - f is the feed-forward gain: 1 for the PID; for the PD of Section 5, the static inverse of the
///   wood-load plant, 1 + Jm/J_W = 2.64 (ERRATA 8), with P = 1.3, D = 0.078, I = 0.
/// With f = 0 and a pure inertia load this is the PD(s) = P + D s of Eq. (17).
/// All gains are non-negative, which is what makes the controller passive.
///
///   PassivePidController pid;
///   pid.configure({}, 1.0 / 3000.0);          // P = 10, D = 0.1, I = 4, f_ro = 1 Hz
///   ControllerOutput out = pid.update(input);

#include <optional>
#include <string>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/first_order_filter.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// The law of PassivePidController (law_controller.hpp).
struct PassivePidLaw {
  static constexpr bool kOutputsSlidingVariable = false;
  static constexpr bool kOutputsReferenceModelTorque = false;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "PassivePidController";
  static constexpr const char* kSummary =
      "Passive PID/PD: tau_m = f tau_d + P e + D LP(s) e' + I / (s + 2 pi f_ro) e.";

  struct Parameters {
    NominalModel nominal;              ///< only k is used, to measure tau_s
    double p_gain = 10.0;              ///< P [-]
    double i_gain = 4.0;               ///< I [1/s]
    double d_gain = 0.1;               ///< D [s]
    double integral_rolloff = 1.0;     ///< f_ro [Hz]; 0 = pure integrator
    double derivative_cutoff = 300.0;  ///< low-pass of e_p' [Hz]; 0 = none
    double feedforward_gain = 1.0;     ///< f [-]
    double torque_limit = 2.0;         ///< |tau_m| <= torque_limit [Nm]

    /// The fields a scenario file sets (controller.p_gain, ...).
    template <class V>
    void visit(V& v) {
      law_fields::visit_nominal_and_limit(v, *this);
      v.field("p_gain", p_gain, law_fields::kProportionalGain);
      v.field("i_gain", i_gain,
              {"1/s", closed(0.0, 1.0e5),
               "integral gain I, the integral rolled off as I / (s + 2 pi f_ro)"});
      v.field("d_gain", d_gain, law_fields::kDerivativeGain);
      v.field("integral_rolloff", integral_rolloff,
              {"Hz", closed(0.0, law_fields::kMaxFrequency),
               "roll-off f_ro of the leaky integral (ERRATA 7); 0 = a pure integrator"});
      v.field("derivative_cutoff", derivative_cutoff,
              {"Hz", closed(0.0, 1.0e5), "first-order roll-off of the derivative; 0 = none"});
      v.field("feedforward_gain", feedforward_gain,
              {"", closed(0.0, 100.0), "f of tau_m += f tau_d"});
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  struct State {
    double integral = 0.0;     ///< x of I / (s + 2 pi f_ro): I x is the integral action [Nm s]
    double derivative = 0.0;   ///< filtered e_p' [Nm/s]
    bool initialized = false;  ///< the derivative filter starts on the first sample's value

    template <class V>
    void visit(V& v) {
      v.field("integral", integral,
              {"Nm s", {}, "state x of I / (s + 2 pi f_ro): I x is the integral action"});
      v.field("derivative", derivative, {"Nm/s", {}, "the filtered torque-error rate e_p'"});
      v.field("initialized", initialized,
              {"", {}, "the derivative filter has started on a sample"});
    }
  };

  Parameters configure(const Parameters& parameters, double dt);
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) that this law closes the force loop with.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  FirstOrderFilter integrator;
  FirstOrderFilter derivative_filter;
  double integral_limit = 0.0;    ///< torque_limit / I [Nm s]
  double derivative_limit = 0.0;  ///< kDerivativeMargin torque_limit / D [Nm/s]

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.section("integrator", integrator);
    v.section("derivative_filter", derivative_filter);
    v.field("integral_limit", integral_limit, {"Nm s", {}, "torque_limit / I"});
    v.field("derivative_limit", derivative_limit, {"Nm/s", {}, "bound of the filtered e_p'"});
  }
};

class PassivePidController final : public LawController<PassivePidLaw> {
 public:
  using LawController::LawController;
};

}  // namespace seaforce
