#include "seaforce/monitor/gain_change.hpp"

namespace seaforce::monitor {

std::string gain_change_refusal(const std::string& field, rt::SupervisorState state,
                                rt::FaultSet latched) {
  if (field.rfind("controller.", 0) != 0 || field.size() == 11) {
    return "'" + field +
           "': only controller.* can change while running (allowed: controller.FIELD, e.g. "
           "controller.switching_gain)";
  }
  if (state == rt::SupervisorState::kFault || !latched.empty()) {
    return "'" + field + "' not changed: the supervisor is " + std::string(to_string(state)) +
           " with " + to_string(latched) +
           " latched; gains cannot change while tripped (clear the fault first)";
  }
  return {};
}

}  // namespace seaforce::monitor
