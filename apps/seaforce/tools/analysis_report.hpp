#pragma once
/// What `seaforce analyze` computes for a scenario, as one JSON document that the verb prints as
/// text or writes with --json. Implemented in commands/analyze_report.cpp.
///
/// Sections:
///   surface      the sliding-surface gains and the PD gains of the equivalent control:
///                integral surface (ISM, ILA, ILAR, STW): lambda1, lambda2, Eq. (19)'s
///                k_p = Jm/k lambda2 - 1 and k_d = Jm/k lambda1, natural frequency sqrt(lambda2)
///                and damping lambda1 / (2 sqrt(lambda2)); standard surface (SM): lambda and
///                Eq. (14)'s k_p = -1, k_d = Jm/k lambda; the passive PD and PID: their P and D.
///   switching    the switching gain g [Nm] and the acceleration-estimate error g / Jm it
///                dominates (Eq. (11): v = Jm (theta_h'' - estimate) must stay below g).
///   margins      Eq. (17) with the equivalent control's PD against a pure-inertia human
///                (analysis/pd_loop.hpp), on a log grid of J_h and at the scenario's own human
///                inertias: the paper's mu_g, the classical gain margin, the slowest pole, the
///                delay margin, and the sampled loop at sim.control_rate with
///                sensors.actuation_delay_samples (spectral radius, sampled gain margin).
///                The loop is the *true* plant (plant.*) closed by gains computed from the
///                nominal model: feedback through the measured torque k_nom (theta_m - theta_h)
///                and the current loop kt_true / kt_nom scales both gains by
///                (kt_true / kt_nom) (k_nom / k_true).
///   boundary     ILA and ILAR: Eq. (25) corrected (analysis/boundary_dynamics.hpp): alpha,
///                beta, the cubic, the Routh bound on k_r for the configured psi, the
///                break-even k_r, |eta -> e| at the resonator frequency (and at the reference
///                frequency when it differs) for ILAR over ILA.
/// Numbers: NaN is null, +-infinity the strings "inf" / "-inf".

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "seaforce/analysis/pd_loop.hpp"
#include "seaforce/model/nominal_model.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce::cli {

struct AnalyzeSettings {
  double min_human_inertia = 1.0e-5;  ///< J_h grid [kg m^2]
  double max_human_inertia = 1.0;     ///< [kg m^2]
  std::size_t inertia_points = 11;    ///< [-]; 1 = min_human_inertia alone
  DerivativeKind derivative = DerivativeKind::kBackwardDifference;  ///< sampled-loop e'
  /// Fold the ideal acceleration feed-forward (+ Jm_nom theta_h'', exact for a pure inertia:
  /// theta_h'' = tau_s / (Jl + J_h)) into k_p. Eq. (17) as printed leaves it out; with it the
  /// Jm/(Jl + J_h) term of c0 cancels (ERRATA 12: SM's k_p = -1 then leaves a pole at s = 0).
  bool fold_feedforward = false;

  /// Throws ConfigError naming the option (--inertia-min, ...).
  void validate_or_throw() const;
};

/// The whole report (sections above). Throws ConfigError for settings out of range.
[[nodiscard]] nlohmann::json analyze_scenario(const Scenario& scenario,
                                              const AnalyzeSettings& settings);

/// `analyze gains`: lambda1 = 2 zeta omega, lambda2 = omega^2 (omega = 2 pi bandwidth) and the
/// equivalent control they imply with this nominal model, next to Appendix A's k_p = 0 design.
/// Throws ConfigError naming --bandwidth or --damping when out of range.
[[nodiscard]] nlohmann::json gains_for_bandwidth(double bandwidth, double damping,
                                                 const NominalModel& nominal);

/// A JSON number back as a double: null is NaN, "inf" / "-inf" are infinities.
[[nodiscard]] double json_double(const nlohmann::json& value);

}  // namespace seaforce::cli
