#include "seaforce/sim/reference_parameters.hpp"

#include "seaforce/core/validation.hpp"

namespace seaforce {

// Frequencies up to 1 kHz: beyond a 3 kHz loop's Nyquist band they would only alias.
std::optional<std::string> ReferenceParameters::validate(const std::string& prefix) const {
  Validator v(prefix);
  v.require(kind == ReferenceKind::kSine || kind == ReferenceKind::kStep ||
                kind == ReferenceKind::kSquare || kind == ReferenceKind::kChirp ||
                kind == ReferenceKind::kZero,
            "kind", "unknown value: allowed sine, step, square, chirp, zero")
      .in_range("amplitude", amplitude, -1.0e3, 1.0e3, "Nm")
      .positive("frequency", frequency, 1.0e3, "Hz")
      .positive("frequency_end", frequency_end, 1.0e3, "Hz")
      .in_range("offset", offset, -1.0e3, 1.0e3, "Nm")
      .in_range("start_time", start_time, 0.0, 3600.0, "s");
  return v.error();
}

}  // namespace seaforce
