#include "seaforce/rt/realtime_settings.hpp"

namespace seaforce::rt {

std::string_view to_string(CommandMode mode) noexcept {
  switch (mode) {
    case CommandMode::kTorque:
      return "torque";
    case CommandMode::kCurrent:
      return "current";
  }
  return "unknown";
}

bool parse_setting(std::string_view name, CommandMode& out) noexcept {
  if (name == "torque") {
    out = CommandMode::kTorque;
  } else if (name == "current") {
    out = CommandMode::kCurrent;
  } else {
    return false;
  }
  return true;
}

}  // namespace seaforce::rt
