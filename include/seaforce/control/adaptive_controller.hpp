#pragma once
/// Adaptive force control of Appendix B ([18]), Eqs. (26)-(28):
///   tau_r'' + lambda1 tau_r' + lambda2 tau_r = lambda2 r               (26), r = tau_d
///   e = tau_s - tau_r,   s = e' + lambda e
///   tau_m = Jm/k (tau_r'' - 2 lambda e' - lambda^2 e) + b-hat tau_s' + c-hat tau_s - delta   (27)
///   b-hat' = -rho_b (s tau_s' + sigma b-hat),  c-hat' = -rho_c (s tau_s + sigma c-hat)      (28)
///   delta = epsilon s theta_e',  theta_e' = omega_h (the link velocity estimate)
/// With the true b, c of (Jm/k) tau_s'' + b tau_s' + c tau_s = tau_m the error obeys
/// e'' + 2 lambda e' + lambda^2 e = 0. For a pure inertia load J, b = 0 and c = 1 + Jm/J.
///
/// Choices the paper leaves open (docs/controllers.md):
/// - separate rates rho_b, rho_c: the regressors tau_s' and tau_s differ in scale by ~2 pi f
///   (ERRATA 10), one rate is either too slow for c or unstable for b in a sampled loop;
/// - the reference model is critically damped at reference_bandwidth, discretised exactly, and
///   starts on the measured (tau_s, tau_s') at the first update after reset (bumpless start);
/// - r entering the model is clipped to +-kReferenceEnvelope torque_limit, which bounds tau_r;
/// - the adaptation is forward Euler; each step moves an estimate by at most
///   kMaxEstimateStep estimate_limit, and the estimates are clipped to +-estimate_limit, so a
///   wild sample cannot throw the estimates across their range.
/// ControllerOutput.w carries s, ControllerOutput.tau_r the reference model's output.
///
/// The law's scale (adaptive_law_scale_error). Before the estimates adapt, the only terms of
/// (27) that do not scale with the measured spring torque are multiplied by Jm/k, and the loop
/// e'' + 2 lambda e' + lambda^2 e = (k/Jm) d turns an input disturbance d (the motor friction)
/// into e ~ (k/Jm) / lambda^2 d: below the nominal motor-spring frequency sqrt(k/Jm) / 2 pi the
/// law amplifies it. With a stiff spring the command then cannot overcome the friction, the
/// motor stays stuck, tau_s and tau_s' (the regressors of (28)) stay zero and nothing ever
/// adapts: at k = 1e5 the command was 1e-6 Nm and tau_s exactly 0. configure() refuses a
/// tracking_bandwidth below kMinTrackingBandwidthRatio times that frequency.
///
///   AdaptiveController ad;
///   ad.configure({}, 1.0 / 3000.0);
///   ControllerOutput out = ad.update(input);   // out.tau_r: the reference-model torque

#include <optional>
#include <string>

#include "seaforce/control/controller.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/control/law_fields.hpp"
#include "seaforce/control/reference_model.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

/// tracking_bandwidth / (sqrt(k/Jm) / 2 pi) below this is refused [-]. 0.9 keeps Table 1's
/// spring at 8 Hz (ratio 0.998: poor, 63 mNm RMS held, but tracking) and refuses the default
/// 16 Hz above k = 5.1 Nm/rad (at k = 7 the spring torque never exceeded 3 mNm on the 0.2 Nm sine).
inline constexpr double kMinTrackingBandwidthRatio = 0.9;

/// nullopt when tracking_bandwidth is at least kMinTrackingBandwidthRatio times the nominal
/// motor-spring frequency sqrt(k/Jm) / 2 pi, else the reason and the fields to change.
[[nodiscard]] std::optional<std::string> adaptive_law_scale_error(
    const NominalModel& nominal, double tracking_bandwidth,
    const std::string& prefix = "controller");

/// The law of AdaptiveController (law_controller.hpp).
struct AdaptiveLaw {
  static constexpr bool kOutputsSlidingVariable = false;
  static constexpr bool kOutputsReferenceModelTorque = true;
  /// The controller class's name and one line about it (Python, docs).
  static constexpr const char* kClassName = "AdaptiveController";
  static constexpr const char* kSummary =
      "Appendix B: reference model (26), control (27), adaptation (28).";

  /// |r| entering the reference model is clipped to this times torque_limit [-].
  static constexpr double kReferenceEnvelope = 2.0;
  /// The largest change of an estimate in one sample, as a fraction of estimate_limit [-].
  static constexpr double kMaxEstimateStep = 1.0e-3;

  struct Parameters {
    NominalModel nominal;
    double reference_bandwidth = 8.0;  ///< omega_n / 2 pi of (26) [Hz]
    double tracking_bandwidth = 16.0;  ///< lambda / 2 pi of s = e' + lambda e [Hz]
    double adaptation_rate_b = 0.5;    ///< rho_b [s^2/Nm^2]
    double adaptation_rate_c = 50.0;   ///< rho_c [1/Nm^2]
    double forgetting = 1.0e-4;        ///< sigma of (28), SI units of the regressor products
    double robust_gain = 1.0e-4;       ///< epsilon of delta = epsilon s theta_e' [s^2/rad]
    double initial_b = 0.0;            ///< b-hat(0) [s]
    double initial_c = 1.0;            ///< c-hat(0) [-]
    double estimate_limit = 50.0;      ///< |b-hat|, |c-hat| <= this
    double torque_limit = 2.0;         ///< |tau_m| <= torque_limit [Nm]

    /// The fields a scenario file sets (controller.reference_bandwidth, ...). Cross-field rules
    /// (initial estimates within estimate_limit, the law's scale) are in validate().
    template <class V>
    void visit(V& v) {
      law_fields::visit_nominal_and_limit(v, *this);
      v.field("reference_bandwidth", reference_bandwidth,
              {"Hz", positive(law_fields::kMaxFrequency),
               "critically damped reference model of Eq. (26)"});
      v.field(
          "tracking_bandwidth", tracking_bandwidth,
          {"Hz", positive(law_fields::kMaxFrequency), "lambda of s = e' + lambda e in Eq. (27)"});
      v.field("adaptation_rate_b", adaptation_rate_b,
              {"s^2/Nm^2", closed(0.0, 1.0e9),
               "rho for b-hat (regressor tau_s'), Eq. (28) (ERRATA 10)"});
      v.field("adaptation_rate_c", adaptation_rate_c,
              {"1/Nm^2", closed(0.0, 1.0e9), "rho for c-hat (regressor tau_s), Eq. (28)"});
      v.field("forgetting", forgetting,
              {"", closed(0.0, 1.0e6), "forgetting factor sigma of Eq. (28)"});
      v.field("robust_gain", robust_gain,
              {"s^2/rad", closed(0.0, 1.0), "epsilon of delta = epsilon s theta_e'"});
      v.field("initial_b", initial_b,
              {"s", closed(-1.0e6, 1.0e6), "b-hat at start; within +-estimate_limit"});
      v.field("initial_c", initial_c,
              {"", closed(-1.0e6, 1.0e6),
               "c-hat at start (1 = the spring alone); within +-estimate_limit"});
      v.field("estimate_limit", estimate_limit,
              {"", positive(1.0e6), "safety bound on |b-hat| and |c-hat|"});
    }

    [[nodiscard]] std::optional<std::string> validate(
        const std::string& prefix = "controller") const;
  };
  struct State {
    ReferenceModel::State reference;  ///< tau_r, tau_r'
    double b_hat = 0.0;               ///< [s]
    double c_hat = 1.0;               ///< [-]
    double s = 0.0;                   ///< last tracking measure s = e' + lambda e [Nm/s]
    bool initialized = false;         ///< false until the first update after reset
    [[nodiscard]] bool finite() const noexcept { return is_finite(s); }

    template <class V>
    void visit(V& v) {
      v.section("reference", reference);
      v.field("b_hat", b_hat, {"s", {}, "estimate b-hat of Eq. (28)"});
      v.field("c_hat", c_hat, {"", {}, "estimate c-hat of Eq. (28)"});
      v.field("s", s, {"Nm/s", {}, "last tracking measure s = e' + lambda e"});
      v.field("initialized", initialized, {"", {}, "false until the first update after reset"});
    }
  };

  Parameters configure(const Parameters& parameters, double dt);
  /// The estimates start from initial_b and initial_c.
  [[nodiscard]] State initial_state(const Parameters& p) const noexcept;
  double command(const LawStep<Parameters, State>& step) const noexcept;
  /// The PD of Eq. (17) that this law closes the force loop with.
  [[nodiscard]] EquivalentPdGains equivalent_pd_gains(const Parameters& p) const noexcept;

  ReferenceModel reference;
  double lambda = 0.0;
  double jm_over_k = 0.0;
  double dt = kDefaultControlPeriod;

  /// The configured numbers of the law, for law_image.hpp.
  template <class V>
  void visit_configuration(V& v) {
    v.section("reference", reference);
    v.field("lambda", lambda, {"rad/s", {}, "lambda of s = e' + lambda e"});
    v.field("jm_over_k", jm_over_k, {"s^2", {}, "Jm / k"});
    v.field("dt", dt, {"s", {}, "control period"});
  }
};

class AdaptiveController final : public LawController<AdaptiveLaw> {
 public:
  using LawController::LawController;
  [[nodiscard]] const ReferenceModel& reference_model() const noexcept { return law().reference; }
};

}  // namespace seaforce
