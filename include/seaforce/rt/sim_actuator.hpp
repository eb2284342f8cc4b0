#pragma once
/// The `sim` backend: the built-in plant (SimulatedDrive around SimulatedSea) stepped in
/// process, one control period per write(), so the real-time loop drives a simulated SEA and
/// human exactly as it would drive hardware, faults included.
///
///   SimActuator hw(scenario, {});
///   hw.enable();
///   hw.read(sample);  hw.write({CommandMode::kTorque, 0.1});   // each period

#include "seaforce/rt/actuator_interface.hpp"
#include "seaforce/rt/simulated_drive.hpp"

namespace seaforce::rt {

class SimActuator final : public ActuatorInterface {
 public:
  SimActuator(const Scenario& scenario, const SimulatedDriveOptions& options)
      : drive_(scenario, options) {}

  [[nodiscard]] std::string_view name() const noexcept override { return "sim"; }
  [[nodiscard]] EncoderSpec encoders() const noexcept override { return drive_.encoders(); }

  ReadStatus read(SensorSample& out) noexcept override {
    return drive_.sample(out) ? ReadStatus::kSample : ReadStatus::kNoSample;
  }
  void write(const ActuatorCommand& command) noexcept override {
    drive_.step(command.mode, command.setpoint);
  }
  void enable() noexcept override { drive_.set_enabled(true); }
  void disable() noexcept override { drive_.set_enabled(false); }
  [[nodiscard]] bool enabled() const noexcept override { return drive_.enabled(); }
  void stop() noexcept override { drive_.set_enabled(false); }

  [[nodiscard]] const SimulatedDrive& drive() const noexcept { return drive_; }

 private:
  SimulatedDrive drive_;
};

}  // namespace seaforce::rt
