#pragma once
/// The SEA force loop of Section 4.2 closed by a PD on the error, against a pure-inertia human
/// (Eqs. (15)-(17)); the equivalent controls of SM (Eq. (14)) and ISM (Eq. (19)) are such PDs.
///
///   plant (16):   (Jm/k) tau_s'' + c0 tau_s = tau_m,     c0 = 1 + Jm / (Jl + J_h)
///   control:      tau_m = k_p (tau_d - tau_s) + k_d (tau_d - tau_s)'  (+ feed-forward)
///   closed (17):  F(s) = (k_p + s k_d) / ((Jm/k) s^2 + s k_d + k_p + c0)
///
/// (ERRATA 4: the printed "J/k" of Eq. (16) is Jm/k.) The loop is stable iff k_p > -c0 and
/// k_d > 0. Margins offered:
///  - the paper's "gain margin" mu_g = k_p + c0, the constant term of F's denominator: for SM's
///    k_p = -1 it is Jm / (Jl + J_h), which vanishes as the human inertia grows;
///  - the classical gain margin: the factor K on the loop gain L(s) = (k_p + s k_d) / ((Jm/k) s^2
///    + c0) at which the loop becomes unstable; it exists only for k_p < 0 and is c0 / (-k_p)
///    (tends to 1, i.e. 0 dB, for SM as J_h grows);
///  - the gain crossovers of L, their phase margins and the delay margin;
///  - a sampled-data model: exact zero-order-hold discretisation of (16) at the control rate, an
///    actuation delay of N samples, and the PD with a backward-difference (or sampled-rate)
///    derivative, as one discrete closed-loop state matrix whose spectral radius decides
///    stability.
///
///   PdLoop loop = ism_equivalent_loop(NominalModel{}, 0.01, lambda1, lambda2);  // J_h = 0.01
///   bool ok = continuous_stable(loop);
///   SampledStability s = sampled_stability(loop, {3000.0, 1});

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "seaforce/analysis/dense_matrix.hpp"
#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/model/nominal_model.hpp"
#include "seaforce/model/sea_parameters.hpp"

namespace seaforce {

struct PdLoop {
  double spring_stiffness = 1.040;         ///< k [Nm/rad]
  double motor_inertia = 0.00041;          ///< Jm [kg m^2]
  double link_inertia = kWoodLoadInertia;  ///< Jl [kg m^2]
  double human_inertia = 0.0;              ///< J_h, the human as a pure inertia (15) [kg m^2]
  double proportional_gain = 0.0;          ///< k_p [-]
  double derivative_gain = 0.0;            ///< k_d [s]

  /// c0 = 1 + Jm / (Jl + J_h) [-]: the static stiffness term of Eq. (16).
  [[nodiscard]] double load_coefficient() const noexcept {
    return 1.0 + motor_inertia / (link_inertia + human_inertia);
  }
  /// The first violated constraint, naming "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "pd_loop") const;
};

/// SM's equivalent control (14): k_p = -1, k_d = Jm lambda / k, with lambda of Eq. (12) [rad/s].
[[nodiscard]] PdLoop sm_equivalent_loop(const NominalModel& model, double human_inertia,
                                        double lambda);
/// ISM's equivalent control (19): k_p = Jm lambda2 / k - 1, k_d = Jm lambda1 / k; k_p = 0 for
/// lambda2 = k / Jm (Appendix A). lambda1 [rad/s], lambda2 [rad^2/s^2].
[[nodiscard]] PdLoop ism_equivalent_loop(const NominalModel& model, double human_inertia,
                                         double lambda1, double lambda2);

/// F(s) of Eq. (17).
[[nodiscard]] TransferFunction closed_loop_transfer(const PdLoop& loop);
/// L(s) = (k_p + s k_d) / ((Jm/k) s^2 + c0); unity_feedback(L) = F.
[[nodiscard]] TransferFunction loop_transfer(const PdLoop& loop);
/// The two roots of F's denominator [1/s].
[[nodiscard]] std::vector<std::complex<double>> closed_loop_poles(const PdLoop& loop);

/// k_p > -c0 and k_d > 0.
[[nodiscard]] bool continuous_stable(const PdLoop& loop);
/// mu_g = k_p + c0 [-]: the paper's gain margin; Jm / (Jl + J_h) for k_p = -1.
[[nodiscard]] double paper_gain_margin(const PdLoop& loop);
/// Factor K on the loop gain at which the continuous loop turns unstable: c0 / (-k_p) for
/// k_p < 0 and k_d > 0, kInf when no K > 0 destabilises (k_p >= 0, k_d > 0), 0 when no K > 0
/// stabilises (k_d <= 0).
[[nodiscard]] double classical_gain_margin(const PdLoop& loop);

/// A frequency where |L(j omega)| = 1. L has undamped poles at +-j sqrt(c0 k/Jm), so below that
/// resonance a wrapped phase margin would read negative while the loop is stable; the margin is
/// therefore given as the extra phase lag that puts L(j omega) on -1, in [0, 2 pi). At the
/// crossover above the resonance it is the classical phase margin.
struct GainCrossover {
  double omega = 0.0;         ///< [rad/s]
  double phase_margin = 0.0;  ///< pi + arg L(j omega), taken in [0, 2 pi) [rad]
  double delay = 0.0;         ///< phase_margin / omega: the delay that puts a pole at j omega [s]
};
struct CrossoverAnalysis {
  std::vector<GainCrossover> crossovers;  ///< from the closed-form quartic in omega, ascending
  /// Smallest pure delay that destabilises the (stable) continuous loop, min of the crossover
  /// delays [s]; kInf without crossovers; 0 if the loop is already unstable.
  double delay_margin = kInf;
};
[[nodiscard]] CrossoverAnalysis crossover_analysis(const PdLoop& loop);

enum class DerivativeKind : unsigned char {
  kBackwardDifference,  ///< e'[n] = (e[n] - e[n-1]) / T
  kSampledRate,         ///< e'[n] = -tau_s'(n T), as from velocity sensors (no extra lag)
};

struct SampledLoopSettings {
  double control_rate = 3000.0;  ///< 1 / T, zero-order hold [Hz]
  int delay_samples = 1;         ///< N: the command of period n is applied over period n + N [-]
  DerivativeKind derivative = DerivativeKind::kBackwardDifference;

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sampling") const;
};

/// The discrete closed-loop state matrix (tau_d = 0), state z[n] = [tau_s(nT), tau_s'(nT),
/// tau_s((n-1)T) (backward difference only), u[n-1], ..., u[n-N]]. Dimension 2 + (1) + N.
[[nodiscard]] DenseMatrix sampled_state_matrix(const PdLoop& loop,
                                               const SampledLoopSettings& settings);

struct SampledStability {
  double spectral_radius = kNaN;  ///< max |eigenvalue| of the closed-loop state matrix [-]
  bool stable = false;            ///< spectral_radius < 1
  /// ln(spectral_radius) / T: the continuous-equivalent rate of the slowest mode [1/s]
  /// (negative when stable; tends to max Re(pole) of F as the rate grows).
  double decay_rate = kNaN;
};
[[nodiscard]] SampledStability sampled_stability(const PdLoop& loop,
                                                 const SampledLoopSettings& settings);

/// The factor K on both PD gains at which the sampled loop changes stability, found by a
/// geometric scan (ratio 1.1) from K = 1 and bisection to 1e-9 relative: > 1 for a stable loop
/// (kInf if still stable at K = 1e6), < 1 for an unstable one (0 if unstable down to 1e-6).
/// Assumes the stable gains form one interval around K = 1, as they do for this loop.
[[nodiscard]] double sampled_gain_margin(const PdLoop& loop, const SampledLoopSettings& settings);

/// Every margin of one loop.
struct PdLoopMargins {
  PdLoop loop;
  bool continuous_stable = false;
  double paper_gain_margin = kNaN;      ///< mu_g [-]
  double classical_gain_margin = kNaN;  ///< [-], kInf when none
  double dominant_pole_real = kNaN;     ///< max Re(pole of F) [1/s]
  double delay_margin = kNaN;           ///< continuous, [s]
  SampledStability sampled;
  double sampled_gain_margin = kNaN;  ///< [-]
};
[[nodiscard]] PdLoopMargins pd_loop_margins(const PdLoop& loop,
                                            const SampledLoopSettings& settings);

/// Margins of SM's equivalent control (k_p = -1) against ISM's with k_p = 0 over a logarithmic
/// grid of human inertia.
struct PdMarginSweepSettings {
  NominalModel model;  ///< k, Jm, Jl (kt unused)
  /// lambda of SM's surface (12) [rad/s]; NaN = lambda1, so both controllers share k_d and
  /// differ only in k_p.
  double sm_lambda = kNaN;
  double lambda1 = kNaN;              ///< [rad/s]; NaN = 2 sqrt(k/Jm) (ERRATA 2)
  double min_human_inertia = 1.0e-5;  ///< [kg m^2]
  double max_human_inertia = 1.0;     ///< [kg m^2]
  std::size_t points = 31;            ///< grid size [-]
  SampledLoopSettings sampling;

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "sweep") const;
};
struct PdMarginPoint {
  double human_inertia = 0.0;  ///< J_h [kg m^2]
  PdLoopMargins sm;            ///< k_p = -1, k_d = Jm sm_lambda / k
  PdLoopMargins ism;           ///< k_p = 0 (lambda2 = k/Jm), k_d = Jm lambda1 / k
};
[[nodiscard]] std::vector<PdMarginPoint> pd_margin_sweep(const PdMarginSweepSettings& settings);

}  // namespace seaforce
