#pragma once
/// The configuration of any controller, as it appears in a scenario file under `controller:`.
/// One flat struct so that `controller.switching_gain` means the same thing for SM, ISM, ILA and
/// ILAR; make_controller() (any_controller.hpp) turns it into the parameters of the chosen law.
///
/// Defaults are Section 5's values with the ERRATA corrections:
///   lambda1 = 2 sqrt(k/Jm) = 100.73 rad/s, lambda2 = k/Jm = 2536.6 rad^2/s^2 (ERRATA 2): the
///   critically damped 8.0 Hz dynamics with k_p = 0 (Appendix A), switching gain 0.5 Nm,
///   Phi = 20 Nm/s, w_th = 30 Nm/s, resonator at 4 Hz.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

enum class ControllerKind : std::uint8_t {
  kSm,        ///< standard surface (12), equivalent control (14), sign switching
  kIsm,       ///< integral surface (18), equivalent control (19), re-initialisation (20)
  kIla,       ///< ISM with the linear boundary of Eq. (7)
  kIlar,      ///< ILA with the resonator inside the boundary, Eqs. (21)-(22)
  kStw,       ///< super-twisting on the integral surface
  kPid,       ///< passive PID with a rolled-off (leaky) integral
  kPd,        ///< passive PD, pole placement on the wood load
  kAdaptive,  ///< Appendix B, Eqs. (26)-(28)
};

/// "sm", "ism", ... ; parse returns nullopt for an unknown name.
[[nodiscard]] std::string_view to_string(ControllerKind kind) noexcept;
[[nodiscard]] std::optional<ControllerKind> parse_controller_kind(std::string_view name) noexcept;
/// One line describing the law, for `seaforce controllers`.
[[nodiscard]] std::string_view describe(ControllerKind kind) noexcept;

struct ResonatorConfig {
  double frequency = 4.0;  ///< omega_r / 2 pi [Hz]: the task frequency
  double damping = 0.9;    ///< psi [-]: "slightly < 1" (ERRATA 6)
  double gain = 0.2;       ///< k_r [s/Nm]: not given by the paper; see docs/controllers.md
};

struct SuperTwistingConfig {
  /// alpha of u = -alpha |w|^(1/2) sign(w) + z [Nm/(Nm/s)^(1/2)]; the default is Levant's
  /// 1.5 sqrt(beta Jm/k) for beta = 20 (docs/controllers.md)
  double proportional_gain = 0.13;
  /// beta of z' = -beta sign(w) [Nm/s]
  double integral_gain = 20.0;
  /// |z| <= this: "the amplitude of the term with the discontinuous derivative", 0.2 Nm (Table 2)
  double integral_limit = 0.2;
};

struct PassivePidConfig {
  double p_gain = 10.0;              ///< P [-]
  double i_gain = 4.0;               ///< I [1/s], integral rolled off as I / (s + 2 pi f_ro)
  double d_gain = 0.1;               ///< D [s]
  double integral_rolloff = 1.0;     ///< f_ro [Hz] (ERRATA 7)
  double derivative_cutoff = 300.0;  ///< first-order roll-off of the derivative [Hz]; 0 = none
  double feedforward_gain = 1.0;     ///< tau_m += feedforward_gain tau_d
};

struct AdaptiveConfig {
  double reference_bandwidth = 8.0;  ///< critically damped reference model (26) [Hz]
  double tracking_bandwidth = 16.0;  ///< lambda of s = e' + lambda e, in Eq. (27) [Hz]; not
                                     ///< in the paper, tuned in docs/controllers.md
  double adaptation_rate_b = 0.5;    ///< rho for b-hat (regressor tau_s') (ERRATA 10)
  double adaptation_rate_c = 50.0;   ///< rho for c-hat (regressor tau_s)
  double forgetting = 1.0e-4;        ///< sigma, the forgetting factor of Eq. (28) [-] (SI)
  double robust_gain = 1.0e-4;       ///< epsilon of delta = epsilon s theta_e'
  double initial_b = 0.0;            ///< b-hat(0) [s]
  double initial_c = 1.0;            ///< c-hat(0) [-]: the spring alone
  double estimate_limit = 50.0;      ///< |b-hat|, |c-hat| bounded for safety
};

struct ControllerConfig {
  ControllerKind kind = ControllerKind::kIla;
  NominalModel nominal;
  /// Surface gains; NaN = derive from the nominal model with k_p = 0 (lambda2 = k/Jm) and
  /// critical damping (lambda1 = 2 sqrt(k/Jm)), Appendix A.
  double lambda1 = kNaN;                 ///< [rad/s]
  double lambda2 = kNaN;                 ///< [rad^2/s^2]
  double switching_gain = 0.5;           ///< g [Nm] (Table 2's k; ERRATA 3)
  double boundary_layer = 20.0;          ///< Phi [Nm/s]
  double reset_threshold = 30.0;         ///< w_th [Nm/s]
  bool reinitialize = true;              ///< Eq. (20) on |w| > w_th and at start
  bool acceleration_feedforward = true;  ///< the + Jm theta_h''-hat term of Eqs. (14), (19)
  double torque_limit = 2.0;             ///< |tau_m| <= torque_limit [Nm]
  ResonatorConfig resonator;
  SuperTwistingConfig stw;
  PassivePidConfig pid;
  /// Passive PD: Section 5 gains, static inverse of the wood-load plant as feed-forward
  /// (ERRATA 8): (1 + Jm/J_W) = 2.64.
  PassivePidConfig pd{1.3, 0.0, 0.078, 1.0, 300.0, 2.64};
  AdaptiveConfig adaptive;

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "controller") const;
};

}  // namespace seaforce
