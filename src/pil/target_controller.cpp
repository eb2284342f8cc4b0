#include "seaforce/pil/target_controller.hpp"

#include <vector>

#include "seaforce/c/seaforce_pil_frame.h"

namespace seaforce::pil {

TargetController::TargetController(QemuTarget& target, const Parameters& parameters)
    : target_(&target) {
  configure(parameters, 0.0);
}

void TargetController::configure(const Parameters& parameters, double /*dt*/) {
  parameters_ = parameters;
  if (!send_image()) throw PilError("pil: " + state_.failure);
}

bool TargetController::send_image() {
  std::vector<std::uint8_t> payload(SF_PIL_IMAGE_SIZE);
  sf_pil_encode_image(payload.data(), &parameters_.image);
  std::vector<std::uint8_t> reply;
  if (!target_->exchange(SF_PIL_INIT, payload, SF_PIL_INIT_REPLY, reply) || reply.size() != 4) {
    state_.failed = true;
    state_.failure = "the firmware did not take the image: " + target_->failure();
    return false;
  }
  const std::uint32_t status = sf_pil_get_u32(reply.data());
  if (status != SF_OK) {
    state_.failed = true;
    state_.failure =
        "the firmware refused the image: sf_status " + std::to_string(status) +
        " (seaforce_control.h; a wrong layout means the firmware was built from other sources)";
    return false;
  }
  return true;
}

void TargetController::reset() noexcept {
  if (state_.failed) return;
  try {
    send_image();
  } catch (...) {
    // reset() is noexcept: an allocation failure is a dead target like any other.
    state_.failed = true;
    state_.failure = "reset failed";
  }
}

ControllerOutput TargetController::update(const ControllerInput& in) noexcept {
  ControllerOutput out;
  out.status.set(kStatusInvalidInput);
  if (state_.failed) return out;
  const sf_input input{in.tau_d,   in.tau_d_dot, in.tau_d_ddot, in.theta_m,
                       in.theta_h, in.omega_m,   in.omega_h,    in.alpha_h};
  std::uint8_t payload[SF_PIL_INPUT_SIZE];
  sf_pil_encode_input(payload, &input);
  try {
    std::vector<std::uint8_t> reply;
    reply.reserve(SF_PIL_UPDATE_REPLY_SIZE);
    if (!target_->exchange(SF_PIL_UPDATE, payload, SF_PIL_UPDATE_REPLY, reply) ||
        reply.size() != SF_PIL_UPDATE_REPLY_SIZE) {
      state_.failed = true;
      state_.failure = target_->failure();
      return out;
    }
    const std::uint32_t ticks = sf_pil_get_u32(reply.data() + 28);
    const std::uint32_t stack = sf_pil_get_u32(reply.data() + 32);
    const double tau_m = sf_pil_get_f64(reply.data());
    if (!is_finite(tau_m)) {
      state_.failed = true;
      state_.failure = "the firmware returned a non-finite torque";
      return out;
    }
    ++state_.updates;
    state_.ticks_sum += ticks;
    if (ticks > state_.ticks_max) state_.ticks_max = ticks;
    if (stack > state_.stack_max) state_.stack_max = stack;
    return ControllerOutput{tau_m, sf_pil_get_f64(reply.data() + 8),
                            sf_pil_get_f64(reply.data() + 16),
                            ControllerStatus{sf_pil_get_u16(reply.data() + 24)}};
  } catch (...) {
    state_.failed = true;
    state_.failure = "out of memory while reading the reply";
    return out;
  }
}

}  // namespace seaforce::pil
