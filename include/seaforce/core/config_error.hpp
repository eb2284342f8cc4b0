#pragma once
#include <stdexcept>
#include <string>

namespace seaforce {

/// Thrown at configuration time only (configure(), constructors of simulators, config loading),
/// never from update(). The message names the field, the value and the allowed range.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace seaforce
