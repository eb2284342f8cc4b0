#pragma once
/// The controller of a processor-in-the-loop run: a Controller (controller.hpp) whose update()
/// sends the sensor values to the firmware on the emulated microcontroller and returns the
/// torque the firmware computed, so that the simulator runs the closed loop with the target's
/// controller in lock-step.
///
///   QemuTarget target(settings);
///   TargetController controller(target, {image_of(any_controller)});   // restores it there
///   run_closed_loop(sea, controller, reference, trace);
///   if (controller.state().failed) ...   // the firmware stopped answering: zero torque since
///
/// This is a test harness, not a real-time controller: update() waits on a socket (at most the
/// reply timeout). It never throws: a target that does not answer, or answers with a frame
/// that fails its check, is a fault from then on, and every later update() commands zero torque
/// with kStatusInvalidInput at once.

#include <cstdint>
#include <string>

#include "seaforce/c/seaforce_control.h"
#include "seaforce/control/controller.hpp"
#include "seaforce/pil/qemu_target.hpp"

namespace seaforce::pil {

class TargetController {
 public:
  struct Parameters {
    sf_image image{};  ///< what the firmware restores its controller from
  };
  /// What the target measured of its updates.
  struct State {
    std::uint64_t updates = 0;    ///< updates the firmware answered
    std::uint64_t ticks_sum = 0;  ///< SysTick ticks of those updates
    std::uint32_t ticks_max = 0;  ///< of the slowest update
    std::uint32_t stack_max = 0;  ///< deepest stack an update used [bytes]
    bool failed = false;          ///< the firmware stopped answering or refused the image
    std::string failure;          ///< why
  };

  /// Sends the image; PilError when the firmware refuses it (naming its sf_status) or does not
  /// answer.
  TargetController(QemuTarget& target, const Parameters& parameters);

  /// Not real-time: restores the image on the target again. PilError as the constructor.
  void configure(const Parameters& parameters, double dt);
  /// Restores the image again, which resets the firmware's controller.
  void reset() noexcept;
  [[nodiscard]] ControllerOutput update(const ControllerInput& in) noexcept;

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] const Parameters& parameters() const noexcept { return parameters_; }

 private:
  bool send_image();

  QemuTarget* target_;
  Parameters parameters_;
  State state_;
};

}  // namespace seaforce::pil
