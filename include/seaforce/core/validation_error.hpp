#pragma once
/// A rejected configuration value, kept structured until it reaches a user: the field's dotted
/// path, the value and what was allowed. Formatted to text only at the edges (message()), so
/// that a caller which wants to know the field reads `path` instead of parsing the message.

#include <optional>
#include <string>

namespace seaforce {

struct ValidationError {
  std::string path;     ///< "controller.switching_gain"
  std::string value;    ///< the rejected value as text, e.g. "-1"
  std::string allowed;  ///< the allowed range, e.g. "[0, 100]", or names: "sine, step"
  std::string unit;     ///< e.g. "Nm"; may be empty
  /// Empty when the value lies outside `allowed`. Otherwise the rule of the struct it breaks,
  /// read after the value: "leaves no time for the chirp: must be < sim.duration = 2 s".
  std::string rule = {};

  /// "controller.switching_gain = -1 is out of range: allowed [0, 100] Nm", or for a rule
  /// "reference.start_time = 2 leaves no time for the chirp: must be < sim.duration = 2 s".
  [[nodiscard]] std::string message() const;
};

/// The message of error, if any: the text edge of a check that returns a ValidationError.
[[nodiscard]] std::optional<std::string> message_of(const std::optional<ValidationError>& error);

}  // namespace seaforce
