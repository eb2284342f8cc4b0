#pragma once
/// A rejected configuration value, kept structured until it reaches a user: the field's dotted
/// path, the value and what was allowed. Formatted to text only at the edges (message()), so
/// that a caller which wants to know the field reads `path` instead of parsing the message.

#include <string>

namespace seaforce {

struct ValidationError {
  std::string path;     ///< "controller.switching_gain"
  std::string value;    ///< the rejected value as text, e.g. "-1"
  std::string allowed;  ///< the allowed range, e.g. "[0, 100]"
  std::string unit;     ///< e.g. "Nm"; may be empty

  /// "controller.switching_gain = -1 is out of range: allowed [0, 100] Nm"
  [[nodiscard]] std::string message() const;
};

}  // namespace seaforce
