#pragma once
/// A first-order lag, y' = -a y + b u, in its two uses:
///   low-pass         y' = omega_c (u - y)       (a = omega_c, b = omega_c), DC gain 1
///   leaky integrator x' = -omega_ro x + u       (a = omega_ro, b = 1),      I/(s + omega_ro)
/// Discretised exactly for an input held over the sample (zero-order hold) and applied at the end
/// of the interval, so the current sample acts at once and no extra delay is added:
///   y[n] = p y[n-1] + q u[n],   p = exp(-a dt),   q = b (1 - p) / a   (q = b dt when a = 0).
/// Stable for every a >= 0 and dt > 0. The state is one double kept by the owner.
///
///   auto lp = FirstOrderFilter::low_pass(300.0, 1.0 / 3000.0);
///   y = lp.next(y, u);

namespace seaforce {

class FirstOrderFilter {
 public:
  /// A pass-through (y = u).
  constexpr FirstOrderFilter() noexcept = default;

  /// cutoff [Hz] >= 0; 0 = pass-through (y = u). dt [s] > 0.
  [[nodiscard]] static FirstOrderFilter low_pass(double cutoff, double dt) noexcept;
  /// rolloff [Hz] >= 0; 0 = a pure (Euler) integrator. dt [s] > 0.
  [[nodiscard]] static FirstOrderFilter leaky_integrator(double rolloff, double dt) noexcept;

  /// The next value from the previous one and the current input.
  [[nodiscard]] constexpr double next(double previous, double input) const noexcept {
    return pole_ * previous + input_gain_ * input;
  }
  [[nodiscard]] constexpr double pole() const noexcept { return pole_; }              ///< p [-]
  [[nodiscard]] constexpr double input_gain() const noexcept { return input_gain_; }  ///< q

  /// The configured numbers, for law_image.hpp (a target restores them instead of configuring).
  template <class V>
  void visit_configuration(V& v) {
    v.field("pole", pole_, {"", {}, "p of y = p y_prev + q u"});
    v.field("input_gain", input_gain_, {"", {}, "q of y = p y_prev + q u"});
  }

 private:
  constexpr FirstOrderFilter(double pole, double input_gain) noexcept
      : pole_(pole), input_gain_(input_gain) {}
  double pole_ = 0.0;
  double input_gain_ = 1.0;
};

}  // namespace seaforce
