#pragma once
/// The resonator R(s) of Eq. (22), the internal model of a periodic task of frequency omega_r:
///   R(s) = omega_r^2 / (s^2 + 2 psi omega_r s + omega_r^2).
///
/// Discretised with the bilinear (Tustin) transform pre-warped at omega_r,
///   s = K (z - 1) / (z + 1),   K = omega_r / tan(omega_r dt / 2),
/// and run as a biquad in direct form II transposed. Why this discretisation:
///   - the frequency response is exact at omega_r, the only frequency the internal model is for:
///     |R| = 1 / (2 psi) and phase -90 degrees there, whatever the sampling rate;
///   - the left half plane maps inside the unit circle, so the discrete filter is stable for every
///     psi > 0, however light the damping (forward Euler is not; ZOH adds half a sample of lag);
///   - the DC gain stays exactly 1 (z = 1 gives s = 0).
/// Elsewhere the frequency axis is warped by tan(omega dt/2)/(omega dt/2) - 1: 0.37% at 100 Hz
/// with dt = 1/3000 s. Direct form II transposed keeps two states and has good round-off
/// behaviour for poles close to z = 1 (omega_r dt = 0.008 at 4 Hz, 3 kHz).
///
///   Resonator r;
///   r.configure(4.0, 0.9, 1.0 / 3000.0);
///   Resonator::State s;
///   double y = r.step(s, x);

#include <complex>
#include <string>

#include "seaforce/core/field_spec.hpp"

namespace seaforce {

/// The resonator of ILAR as configured: R(s) and the gain k_r of Eq. (21).
struct ResonatorConfig {
  double frequency = 4.0;  ///< omega_r / 2 pi [Hz]: the task frequency
  double damping = 0.9;    ///< psi [-]: "slightly < 1" (ERRATA 6)
  double gain = 0.2;       ///< k_r [s/Nm]: not given by the paper; see docs/controllers.md

  template <class V>
  void visit(V& v) {
    v.field("frequency", frequency,
            {"Hz", positive(1.0e3), "resonator frequency omega_r / 2 pi: the task frequency"});
    v.field("damping", damping,
            {"", positive(10.0), "resonator damping psi of Eq. (22) (ERRATA 6)"});
    v.field("gain", gain, {"s/Nm", closed(0.0, 100.0), "resonator gain k_r of Eq. (21)"});
  }
};

class Resonator {
 public:
  /// y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
  struct Coefficients {
    double b0 = 1.0, b1 = 0.0, b2 = 0.0;
    double a1 = 0.0, a2 = 0.0;
  };
  /// The two delay elements of direct form II transposed [units of the input].
  struct State {
    double z1 = 0.0;
    double z2 = 0.0;

    template <class V>
    void visit(V& v) {
      v.field("z1", z1, {"", {}, "first delay element of the biquad"});
      v.field("z2", z2, {"", {}, "second delay element of the biquad"});
    }
  };

  /// frequency: omega_r / 2 pi [Hz], 0 < frequency < 0.45 / dt; damping: psi [-] in (0, 10];
  /// dt [s] > 0. Throws ConfigError naming "<prefix>.frequency" etc.
  void configure(double frequency, double damping, double dt,
                 const std::string& prefix = "controller.resonator");

  /// One sample. Stable and bounded for a bounded input.
  [[nodiscard]] double step(State& state, double x) const noexcept {
    const double y = c_.b0 * x + state.z1;
    state.z1 = c_.b1 * x - c_.a1 * y + state.z2;
    state.z2 = c_.b2 * x - c_.a2 * y;
    return y;
  }

  /// The discrete response at z = exp(j omega dt); omega [rad/s].
  [[nodiscard]] std::complex<double> frequency_response(double omega) const noexcept;
  /// Eq. (22) at s = j omega; omega [rad/s].
  [[nodiscard]] std::complex<double> continuous_response(double omega) const noexcept;

  [[nodiscard]] const Coefficients& coefficients() const noexcept { return c_; }
  [[nodiscard]] double natural_frequency() const noexcept { return omega_r_; }  ///< [rad/s]
  [[nodiscard]] double damping() const noexcept { return damping_; }            ///< psi [-]

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.field("b0", c_.b0, {"", {}, "biquad numerator"});
    v.field("b1", c_.b1, {"", {}, "biquad numerator"});
    v.field("b2", c_.b2, {"", {}, "biquad numerator"});
    v.field("a1", c_.a1, {"", {}, "biquad denominator"});
    v.field("a2", c_.a2, {"", {}, "biquad denominator"});
    v.field("omega_r", omega_r_, {"rad/s", {}, "omega_r"});
    v.field("damping", damping_, {"", {}, "psi"});
    v.field("dt", dt_, {"s", {}, "control period"});
  }

 private:
  Coefficients c_;
  double omega_r_ = 0.0;
  double damping_ = 1.0;
  double dt_ = 1.0 / 3000.0;
};

}  // namespace seaforce
