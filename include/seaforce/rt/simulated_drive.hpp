#pragma once
/// A drive with a simulated SEA and human behind it (SimulatedSea): what both the in-process
/// `sim` backend and `seaforce drive-sim` run. Each step() is one period of the drive: the
/// setpoint (zero when the power stage is off) goes through the plant, then the encoders are
/// latched into a SensorSample as a real drive would report them: free-running counters of
/// counter_bits bits (optionally offset, to start near a wrap-around), the velocity estimates,
/// the applied torque, a sequence number and the drive's clock. Scheduled sensor faults
/// (sample_fault_injector.hpp) are applied last.
///
/// Real-time safe after construction.

#include <cstdint>

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/sample_fault_injector.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sim/simulated_sea.hpp"

namespace seaforce::rt {

struct SimulatedDriveOptions {
  int counter_bits = 32;              ///< width of the encoder counters [bits], 8..32
  std::uint32_t counter_offset = 0;   ///< added to both raw counters [counts]
  std::uint32_t sequence_offset = 0;  ///< the first sample's sequence number
  int sequence_bits = 32;             ///< width of the sample counter [bits], 8..32
  SampleFaultInjector faults;         ///< scheduled sensor faults
};

/// The encoders a scenario implies: 360 / sensors.encoder_resolution_deg counts per revolution
/// (2^20 when quantisation is off), the given width and offset as the zero count.
[[nodiscard]] EncoderSpec encoder_spec_for(const Scenario& scenario, int counter_bits,
                                           std::uint32_t counter_offset) noexcept;

class SimulatedDrive {
 public:
  /// Validates the scenario (ConfigError) and latches the sample at t = 0.
  SimulatedDrive(const Scenario& scenario, const SimulatedDriveOptions& options);

  [[nodiscard]] const EncoderSpec& encoders() const noexcept { return encoders_; }

  void set_enabled(bool enabled) noexcept { enabled_ = enabled; }
  [[nodiscard]] bool enabled() const noexcept { return enabled_; }
  /// Extra status bits reported with every sample (e.g. kFeedbackWatchdog).
  void set_status_bits(std::uint16_t bits) noexcept { extra_status_ = bits; }

  /// One drive period with this command: torque [Nm] or current [A] per mode.
  void step(CommandMode mode, double setpoint) noexcept;

  /// The sample latched by the last step() (or at t = 0); false when a scheduled fault drops
  /// it (the drive then sends nothing this period).
  [[nodiscard]] bool sample(SensorSample& out) const noexcept {
    out = sample_;
    return delivered_;
  }
  [[nodiscard]] const SimulatedSea& sea() const noexcept { return sea_; }
  /// Samples latched so far, the one at t = 0 included.
  [[nodiscard]] std::uint64_t samples() const noexcept { return index_ + 1; }

 private:
  void latch() noexcept;

  SimulatedSea sea_;
  SimulatedDriveOptions options_;
  EncoderSpec encoders_;
  double torque_constant_;  // nominal kt [Nm/A], to turn a current setpoint into a torque
  double torque_limit_;     // the drive's own saturation [Nm]
  double rad_per_count_;
  bool enabled_ = false;
  bool saturated_ = false;
  std::uint16_t extra_status_ = 0;
  std::uint64_t index_ = 0;
  SensorSample sample_;
  bool delivered_ = true;
};

}  // namespace seaforce::rt
