#pragma once
/// The desired spring torque tau_d(t), with its first two derivatives computed analytically.

#include <cstdint>
#include <optional>
#include <string>

namespace seaforce {

enum class ReferenceKind : std::uint8_t {
  kSine,    ///< offset + amplitude sin(2 pi frequency (t - start_time)), t >= start_time
  kStep,    ///< offset, then offset + amplitude from start_time on
  kSquare,  ///< steps of +-amplitude at the given frequency (repeated steps)
  kChirp,   ///< sine sweeping linearly from frequency to frequency_end over the run
  kZero,    ///< tau_d = 0
};

struct ReferenceParameters {
  ReferenceKind kind = ReferenceKind::kSine;
  double amplitude = 0.2;       ///< [Nm]
  double frequency = 4.0;       ///< [Hz]
  double frequency_end = 20.0;  ///< chirp end frequency [Hz]
  double offset = 0.0;          ///< [Nm]
  double start_time = 0.0;      ///< [s]

  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "reference") const;
  bool operator==(const ReferenceParameters&) const = default;
};

}  // namespace seaforce
