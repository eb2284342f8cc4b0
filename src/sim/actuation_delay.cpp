#include "seaforce/sim/actuation_delay.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

ActuationDelay::ActuationDelay(int samples) : samples_(samples) {
  Validator("sensors")
      .in_range_int("actuation_delay_samples", samples, 0, kCapacity)
      .throw_if_invalid();
  reset();
}

}  // namespace seaforce
