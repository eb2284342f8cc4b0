#pragma once
/// The transport delay between the controller and the drive (EtherCAT at the control rate,
/// Section 5): the command computed at sample k is applied over period k + N.
///
///   ActuationDelay delay(1);
///   double applied = delay.push(tau_command);  // the command of N periods ago (0 at first)

#include <array>

namespace seaforce {

class ActuationDelay {
 public:
  static constexpr int kCapacity = 64;

  /// samples N in [0, 64] (ConfigError naming sensors.actuation_delay_samples).
  explicit ActuationDelay(int samples);

  /// Empties the line: the first N outputs are `value`.
  void reset(double value = 0.0) noexcept {
    buffer_.fill(value);
    index_ = 0;
  }
  /// Stores the new command and returns the one from N pushes ago.
  double push(double command) noexcept {
    if (samples_ == 0) return command;
    const double out = buffer_[index_];
    buffer_[index_] = command;
    index_ = index_ + 1 == samples_ ? 0 : index_ + 1;
    return out;
  }
  [[nodiscard]] int samples() const noexcept { return samples_; }

 private:
  std::array<double, kCapacity> buffer_{};
  int samples_;
  int index_ = 0;
};

}  // namespace seaforce
