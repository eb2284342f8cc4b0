#include "seaforce/rt/link_fault_injector.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce::rt {

std::optional<std::string> LinkFaultOptions::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.in_range("loss", loss, 0.0, 1.0)
      .in_range("duplicate", duplicate, 0.0, 1.0)
      .in_range("corrupt", corrupt, 0.0, 1.0)
      .in_range("delay", delay, 0.0, 1.0)
      .in_range_int("delay_periods", delay_periods, 1, 1000);
  return v.error();
}

}  // namespace seaforce::rt
