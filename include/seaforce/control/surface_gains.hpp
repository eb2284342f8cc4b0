#pragma once
/// Gains of the sliding surfaces and of the equivalent control they imply.
///
/// The integral surface (18) imposes e'' + lambda1 e' + lambda2 e = 0 in the sliding regime, a
/// second-order response of natural frequency omega = sqrt(lambda2) and damping
/// zeta = lambda1 / (2 omega). Substituting the plant (10) gives the equivalent control (19), a PD
/// on the error with
///   k_p = Jm/k lambda2 - 1,   k_d = Jm/k lambda1.
/// Appendix A's safe choice is lambda2 = k/Jm, so k_p = 0 and the effort stays bounded however
/// large the error; with critical damping lambda1 = 2 sqrt(k/Jm). With Table 1 this is
/// 50.4 rad/s = 8.0 Hz (ERRATA 2: Section 5 swaps the two).

#include "seaforce/core/numeric.hpp"
#include "seaforce/model/nominal_model.hpp"

namespace seaforce {

struct SurfaceGains {
  double lambda1 = 0.0;  ///< [rad/s]
  double lambda2 = 0.0;  ///< [rad^2/s^2]

  /// sqrt(lambda2) [rad/s]
  [[nodiscard]] double natural_frequency() const noexcept;
  /// lambda1 / (2 sqrt(lambda2)) [-]
  [[nodiscard]] double damping_ratio() const noexcept;

  template <class V>
  void visit_configuration(V& v) {
    v.field("lambda1", lambda1, {"rad/s", {}, "lambda1"});
    v.field("lambda2", lambda2, {"rad^2/s^2", {}, "lambda2"});
  }
};

/// lambda1 = 2 zeta omega, lambda2 = omega^2 with omega = 2 pi bandwidth.
/// bandwidth [Hz], damping_ratio [-].
[[nodiscard]] SurfaceGains surface_gains_from_bandwidth(double bandwidth,
                                                        double damping_ratio) noexcept;

/// Appendix A: lambda2 = k/Jm (k_p = 0), lambda1 = 2 sqrt(k/Jm) (critically damped).
[[nodiscard]] SurfaceGains surface_gains_without_proportional_action(
    const NominalModel& nominal) noexcept;

/// The PD gains of the equivalent control (19).
struct EquivalentControlGains {
  double k_p = 0.0;  ///< proportional gain on e = tau_s - tau_d [-]
  double k_d = 0.0;  ///< derivative gain on e' [s]

  template <class V>
  void visit_configuration(V& v) {
    v.field("k_p", k_p, {"", {}, "k_p of Eq. (19)"});
    v.field("k_d", k_d, {"s", {}, "k_d of Eq. (19)"});
  }
};

/// k_p = Jm/k lambda2 - 1, k_d = Jm/k lambda1. A k_p within round-off of zero is returned as
/// exactly zero, so that the Appendix A design has no proportional action at all (a residual
/// 1e-16 k_p times a 1e6 error would otherwise leak into the command).
[[nodiscard]] EquivalentControlGains equivalent_control_gains(const SurfaceGains& gains,
                                                              const NominalModel& nominal) noexcept;

/// lambda1, lambda2 with NaN replaced: lambda2 = NaN gives k/Jm (k_p = 0), then lambda1 = NaN
/// gives 2 sqrt(lambda2) (critical damping of whatever lambda2 is).
[[nodiscard]] SurfaceGains resolve_surface_gains(double lambda1, double lambda2,
                                                 const NominalModel& nominal) noexcept;

}  // namespace seaforce
