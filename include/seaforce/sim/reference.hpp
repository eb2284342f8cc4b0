#pragma once
/// The desired spring torque tau_d(t) and its first two derivatives, in closed form (no
/// numerical differentiation, so the tau_d'' feed-forward of Eqs. (13), (19) is exact).
///
///   sine:   tau_d = o + A sin(2 pi f (t - t0))                        for t >= t0, o before
///   step:   tau_d = o + A                                             for t >= t0, o before
///   square: tau_d = o + A sign(sin(2 pi f (t - t0))), +A on [0, 1/2f) for t >= t0, o before
///   chirp:  tau_d = o + A sin(phi),  phi = 2 pi (f0 u + (f1 - f0) u^2 / (2 T)), u = t - t0,
///           sweeping linearly from f0 to f1 over T = duration - t0, then holding f1
///   zero:   tau_d = 0
/// Steps and square waves have zero derivatives away from their jumps (the jump's Dirac
/// impulse is not representable; the controllers' surface re-initialisation handles it).

#include "seaforce/sim/reference_parameters.hpp"

namespace seaforce {

struct ReferenceSample {
  double tau_d = 0.0;       ///< [Nm]
  double tau_d_dot = 0.0;   ///< [Nm/s]
  double tau_d_ddot = 0.0;  ///< [Nm/s^2]
};

class ReferenceGenerator {
 public:
  /// Validates (ConfigError naming reference.<field>); duration [s] is the run length, used by
  /// the chirp.
  ReferenceGenerator(const ReferenceParameters& parameters, double duration);

  /// Real-time safe; finite for every finite t.
  [[nodiscard]] ReferenceSample sample(double t) const noexcept;

  [[nodiscard]] const ReferenceParameters& parameters() const noexcept { return p_; }

 private:
  ReferenceParameters p_;
  double omega_;       // 2 pi f [rad/s]
  double sweep_time_;  // T [s]
  double sweep_rate_;  // (f1 - f0) / T [Hz/s]
};

}  // namespace seaforce
