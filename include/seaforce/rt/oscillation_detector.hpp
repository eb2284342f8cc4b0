#pragma once
/// Recognises a loop that has gone unstable (gains far too high, a wrong sign, a nominal model
/// far from the plant) from two signatures, sample by sample:
///
///   bang-bang    within the last `window` samples, at least `duty` of them at the torque limit
///                (|tau| >= saturation_level torque_limit) and at least `reversals` sign changes
///                between consecutive saturated samples: the command slams from one limit to the
///                other. A limit held with one sign (a large step, a stiff contact) has no
///                reversal and does not count; the torque_saturation check handles that one.
///   growth       the tracking error changes sign `growth_half_cycles` times in a row with a larger
///                peak each half-cycle, every peak above growth_floor and every half-cycle shorter
///                than `window`: an oscillation that builds up before it saturates. Ringing that
///                decays, and noise below the floor, never count.
///
/// Why both: a controller that clamps its own output hides a saturating oscillation from a check
/// on the supervisor's clamp, and a slow instability shows in the error before it saturates.
///
///   OscillationDetector d;
///   d.configure({2.0, 0.95, 600, 0.5, 4, 4, 0.2});
///   if (d.update(tau_command, tau_s - tau_d)) { /* trip */ }
///
/// Real-time safe: a fixed ring of per-sample flags, no allocation; update() is noexcept.

#include <array>
#include <cstdint>

namespace seaforce::rt {

struct OscillationLimits {
  double torque_limit = 2.0;       ///< [Nm]
  double saturation_level = 0.95;  ///< |tau| >= this fraction of torque_limit is saturated [-]
  int window = 600;                ///< [samples], at most OscillationDetector::kMaxWindow
  double duty = 0.5;               ///< saturated fraction of the window [-]
  int reversals = 4;               ///< sign changes between saturated samples within the window
  int growth_half_cycles = 4;      ///< growing error half-cycles in a row; 0 = off
  double growth_floor = 0.2;       ///< a half-cycle's peak |error| must exceed this [Nm]; the
                                   ///< error changes sign only past +-growth_floor / 2
};

class OscillationDetector {
 public:
  static constexpr int kMaxWindow = 6000;  ///< 2 s at 3 kHz [samples]

  void configure(const OscillationLimits& limits) noexcept {
    limits_ = limits;
    reset();
  }
  /// Forgets every sample (e.g. when the controller (re)starts).
  void reset() noexcept;

  /// One period with the command sent and the tracking error (NaN: unknown, the growth signature
  /// then skips the sample). True while a signature is present.
  bool update(double torque, double tracking_error) noexcept;

  [[nodiscard]] int saturated_in_window() const noexcept { return saturated_; }
  [[nodiscard]] int reversals_in_window() const noexcept { return reversals_; }
  [[nodiscard]] int growing_half_cycles() const noexcept { return growth_run_; }

 private:
  static constexpr std::uint8_t kSaturated = 1;
  static constexpr std::uint8_t kReversal = 2;

  bool update_bang_bang(double torque) noexcept;
  bool update_growth(double error) noexcept;

  OscillationLimits limits_;
  std::array<std::uint8_t, kMaxWindow> flags_{};
  int head_ = 0;    // next slot to write
  int filled_ = 0;  // samples in the window so far
  int saturated_ = 0;
  int reversals_ = 0;
  int last_saturated_sign_ = 0;

  int error_sign_ = 0;
  double half_cycle_peak_ = 0.0;
  double previous_peak_ = 0.0;
  int half_cycle_length_ = 0;
  int growth_run_ = 0;
};

}  // namespace seaforce::rt
