#include "seaforce/sim/encoder_quantizer.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

EncoderQuantizer::EncoderQuantizer(double resolution_deg, EncoderReading reading)
    : resolution_(resolution_deg * kPi / 180.0),
      inverse_resolution_(resolution_deg > 0.0 ? 1.0 / (resolution_deg * kPi / 180.0) : 0.0),
      shift_(reading == EncoderReading::kNearest ? 0.5 : 0.0) {
  Validator("sensors")
      .in_range("encoder_resolution_deg", resolution_deg, 0.0, 10.0, "deg")
      .throw_if_invalid();
}

}  // namespace seaforce
