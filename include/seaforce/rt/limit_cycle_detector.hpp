#pragma once
/// Recognises a sustained high-frequency limit cycle of the command (chatter well above the force
/// loop's bandwidth) from the power of the command above a corner frequency:
///
///   y[n]    = HP(tau[n])                 2nd-order Butterworth high-pass at `frequency`
///   P[n]    = P[n-1] + a (y[n]^2 - P[n-1]),   a = 1 - exp(-T / time_constant)
///   trip while sqrt(P[n]) > rms
///
/// The force loop tracks below a few tens of Hz (the equivalent PD's crossover is at 23 Hz,
/// docs/analysis.md), so a command with an RMS above `rms` at hundreds of Hz is neither tracking
/// nor noise: it is the loop ringing against its own delay or saturation. A step of the command
/// puts one short burst through the high-pass, which the averaging spreads over time_constant;
/// only power that lasts reaches the threshold. A steady oscillation of high-passed RMS r > rms
/// trips after -time_constant ln(1 - (rms / r)^2) (from P = 0).
///
///   LimitCycleDetector d;
///   d.configure({100.0, 0.5, 0.05}, 1.0 / 3000.0);
///   if (d.update(tau_command)) { /* trip */ }
///
/// Real-time safe: two filter states, no allocation; update() is noexcept.

namespace seaforce::rt {

struct LimitCycleLimits {
  double frequency = 100.0;     ///< high-pass corner [Hz], below half the sampling rate
  double rms = 0.5;             ///< RMS of the high-passed command that trips [Nm]
  double time_constant = 0.05;  ///< averaging of the power [s]
};

class LimitCycleDetector {
 public:
  /// `period` [s]; the caller has validated frequency < 0.5 / period and the positive fields.
  void configure(const LimitCycleLimits& limits, double period) noexcept;
  /// Forgets the history (e.g. when the controller (re)starts).
  void reset() noexcept;

  /// One period with the command sent; a non-finite command is skipped. True while the
  /// high-passed RMS is above the limit.
  bool update(double torque) noexcept;

  /// The running RMS of the high-passed command [Nm].
  [[nodiscard]] double rms() const noexcept;

 private:
  LimitCycleLimits limits_;
  // Biquad coefficients (normalised, a0 = 1) and its direct-form-I history.
  double b0_ = 0.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool primed_ = false;
  double smoothing_ = 0.0;
  double power_ = 0.0;
  double threshold_power_ = 0.0;
};

}  // namespace seaforce::rt
