#pragma once
/// The sliding variable inside the boundary layer of ILA and ILAR, Eqs. (23)-(25) derived again
/// (ERRATA 5).
///
/// With the equivalent control (19) the surface obeys w' = eta (23), eta being the residual
/// disturbance; the switching term -g h(w), scaled by k/Jm through the plant (10), adds
/// -g (k/Jm) h(w). Inside the boundary h(w) = w / Phi + k_r R(s) w (21), so
///
///   w' = eta - alpha w - beta R(s) w,  alpha = g (k/Jm) / Phi,  beta = g (k/Jm) k_r,
///   R(s) = wr^2 / (s^2 + 2 psi wr s + wr^2)                                          (22)
///
///   w / eta = N(s) / (s^3 + a s^2 + b s + c),   N(s) = s^2 + 2 psi wr s + wr^2,       (25)
///   a = alpha + 2 psi wr,  b = wr^2 + 2 psi wr alpha,  c = wr^2 (alpha + beta).
///
/// ILA (k_r = 0) reduces to 1 / (s + alpha). The cubic is Hurwitz iff a, b, c > 0 and a b > c,
/// which bounds k_r: -1/Phi < k_r < 2 psi (alpha^2 + 2 psi wr alpha + wr^2) / (wr g k/Jm).
/// ILAR's error at wr is below ILA's iff k_r > 4 psi wr / (g k/Jm) (for k_r > 0). The notch N
/// has depth |N(j wr)| = 2 psi wr^2 (against N(0) = wr^2). The tracking error
/// follows from w = e' + lambda1 e + lambda2 integral(e) (18): e = s w / (s^2 + lambda1 s +
/// lambda2). The derivation is in docs/analysis.md.
///
///   BoundaryDynamics d = boundary_dynamics_from(ControllerConfig{});
///   double kr_max = resonator_gain_bound(d).upper;
///   ResonanceGain r = error_gain_at_resonance(d);   // ILAR against ILA at wr

#include <complex>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seaforce/analysis/transfer_function.hpp"
#include "seaforce/control/controller_config.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

struct BoundaryDynamics {
  double switching_gain = 0.5;       ///< g [Nm] (Table 2's k)
  double boundary_layer = 20.0;      ///< Phi [Nm/s]
  double spring_stiffness = 1.040;   ///< nominal k [Nm/rad]
  double motor_inertia = 0.00041;    ///< nominal Jm [kg m^2]
  double resonator_frequency = 4.0;  ///< wr / 2 pi [Hz]
  double resonator_damping = 0.9;    ///< psi [-]
  double resonator_gain = 0.2;       ///< k_r [s/Nm]; 0 = ILA
  double lambda1 = kNaN;             ///< [rad/s]; NaN = 2 sqrt(k/Jm)
  double lambda2 = kNaN;             ///< [rad^2/s^2]; NaN = k/Jm

  [[nodiscard]] double omega_r() const noexcept { return hz_to_rad_per_s(resonator_frequency); }
  /// alpha = g (k/Jm) / Phi [1/s]
  [[nodiscard]] double alpha() const noexcept {
    return switching_gain * (spring_stiffness / motor_inertia) / boundary_layer;
  }
  /// beta = g (k/Jm) k_r [1/s]
  [[nodiscard]] double beta() const noexcept {
    return switching_gain * (spring_stiffness / motor_inertia) * resonator_gain;
  }
  [[nodiscard]] double effective_lambda1() const noexcept;  ///< lambda1 with NaN resolved
  [[nodiscard]] double effective_lambda2() const noexcept;  ///< lambda2 with NaN resolved

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "boundary") const;
};

/// The boundary dynamics of a controller configuration: switching gain, boundary layer, nominal
/// k and Jm, resonator and surface gains (NaN lambdas resolved as ControllerConfig documents).
/// Throws ConfigError for a kind without a linear boundary layer (all but ila and ilar); for
/// ila the resonator is its preset's, with gain 0.
[[nodiscard]] BoundaryDynamics boundary_dynamics_from(const ControllerConfig& config);

struct CubicCoefficients {
  double a = 0.0;  ///< [1/s]
  double b = 0.0;  ///< [1/s^2]
  double c = 0.0;  ///< [1/s^3]
};
/// a, b, c of the corrected Eq. (25).
[[nodiscard]] CubicCoefficients boundary_denominator(const BoundaryDynamics& d);

/// eta -> w, Eq. (25) corrected [(Nm/s) / (Nm/s^2)].
[[nodiscard]] TransferFunction boundary_transfer(const BoundaryDynamics& d);
/// 1 / (s + alpha): ILA, the k_r = 0 limit of Eq. (25) after the common factor N cancels.
[[nodiscard]] TransferFunction ila_boundary_transfer(const BoundaryDynamics& d);
/// The notch N(s) = s^2 + 2 psi wr s + wr^2 alone (the numerator of Eq. (25)) [1/s^2].
[[nodiscard]] TransferFunction resonator_notch(const BoundaryDynamics& d);
/// |N(j wr)| = 2 psi wr^2 [1/s^2].
[[nodiscard]] double notch_depth(const BoundaryDynamics& d);
/// eta -> e: s N(s) / ((s^2 + lambda1 s + lambda2)(s^3 + a s^2 + b s + c)) [Nm / (Nm/s^2)].
[[nodiscard]] TransferFunction boundary_error_transfer(const BoundaryDynamics& d);

/// The open interval of k_r for which the cubic is Hurwitz (Routh-Hurwitz: c > 0 gives the lower
/// end, a b > c the upper one) [s/Nm].
struct ResonatorGainBound {
  double lower = kNaN;  ///< -1 / Phi
  double upper = kNaN;  ///< 2 psi (alpha^2 + 2 psi wr alpha + wr^2) / (wr g k/Jm)
};
[[nodiscard]] ResonatorGainBound resonator_gain_bound(const BoundaryDynamics& d);
/// Routh-Hurwitz on the corrected cubic.
[[nodiscard]] bool boundary_stable(const BoundaryDynamics& d);

/// The k_r above which ILAR's |eta -> e| at wr drops below ILA's: 4 psi wr / (g k/Jm) [s/Nm].
/// From |e_ILAR / e_ILA|(j wr) = 2 psi |alpha + j wr| / |beta - 2 psi wr + j 2 psi alpha|, which
/// is below one iff (beta - 2 psi wr)^2 > (2 psi wr)^2, i.e. beta > 4 psi wr (for beta > 0).
/// A small positive k_r with psi near 1 therefore makes the error at wr *worse*.
[[nodiscard]] double resonator_break_even_gain(const BoundaryDynamics& d);

/// |eta -> e| at wr for ILAR (these parameters) and ILA (same alpha, k_r = 0).
struct ResonanceGain {
  double ilar = kNaN;      ///< [Nm / (Nm/s^2)]
  double ila = kNaN;       ///< [Nm / (Nm/s^2)]
  double relative = kNaN;  ///< ilar / ila [-]: below 1 where the resonator helps
};
[[nodiscard]] ResonanceGain error_gain_at_resonance(const BoundaryDynamics& d);

struct BoundarySweepSettings {
  double min_frequency = 0.1;    ///< peak search grid [Hz]
  double max_frequency = 200.0;  ///< [Hz]
  std::size_t points = 400;      ///< [-]
};
struct BoundarySweepPoint {
  double resonator_damping = 0.0;  ///< psi [-]
  double resonator_gain = 0.0;     ///< k_r [s/Nm]
  double gain_bound = kNaN;        ///< upper k_r bound at this psi [s/Nm]
  double break_even_gain = kNaN;   ///< resonator_break_even_gain at this psi [s/Nm]
  bool stable = false;
  ResonanceGain at_resonance;
  /// max over the grid of |eta -> e(j 2 pi f)| relative to ILA's peak [-]: the price paid
  /// elsewhere for the notch (NaN when unstable).
  double relative_peak = kNaN;
  double peak_frequency = kNaN;  ///< where ILAR's |eta -> e| peaks [Hz]
};
/// Every (psi, k_r) pair, psi outermost; the other parameters from base.
[[nodiscard]] std::vector<BoundarySweepPoint> boundary_sweep(
    const BoundaryDynamics& base, std::span<const double> resonator_damping,
    std::span<const double> resonator_gain, const BoundarySweepSettings& settings = {});

}  // namespace seaforce
