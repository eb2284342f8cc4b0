#pragma once
/// The desired spring torque tau_d(t), with its first two derivatives computed analytically.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "seaforce/core/field_spec.hpp"
#include "seaforce/core/validation_error.hpp"

namespace seaforce {

enum class ReferenceKind : std::uint8_t {
  kSine,    ///< offset + amplitude sin(2 pi frequency (t - start_time)), t >= start_time
  kStep,    ///< offset, then offset + amplitude from start_time on
  kSquare,  ///< steps of +-amplitude at the given frequency (repeated steps)
  kChirp,   ///< sine sweeping linearly from frequency to frequency_end over the run
  kZero,    ///< tau_d = 0
};
inline constexpr std::array<std::string_view, 5> kReferenceKindNames = {"sine", "step", "square",
                                                                        "chirp", "zero"};
[[nodiscard]] constexpr std::span<const std::string_view> field_choices(ReferenceKind) noexcept {
  return kReferenceKindNames;
}

struct ReferenceParameters {
  ReferenceKind kind = ReferenceKind::kSine;
  double amplitude = 0.2;       ///< [Nm]
  double frequency = 4.0;       ///< [Hz]
  double frequency_end = 20.0;  ///< chirp end frequency [Hz]
  double offset = 0.0;          ///< [Nm]
  double start_time = 0.0;      ///< [s]

  // Frequencies up to 1 kHz: beyond a 3 kHz loop's Nyquist band they would only alias.
  template <class V>
  void visit(V& v) {
    v.field("kind", kind,
            {.doc = "shape of tau_d: sine, step, square (repeated steps), chirp (linear sweep "
                    "from frequency to frequency_end), zero"});
    v.field("amplitude", amplitude, {"Nm", closed(-1.0e3, 1.0e3), "amplitude of tau_d"});
    v.field("frequency", frequency,
            {"Hz", positive(1.0e3), "frequency (sine, square; chirp start)"});
    v.field("frequency_end", frequency_end, {"Hz", positive(1.0e3), "chirp end frequency"});
    v.field("offset", offset, {"Nm", closed(-1.0e3, 1.0e3), "constant added to tau_d"});
    v.field(
        "start_time", start_time,
        {"s", closed(0.0, 3600.0), "tau_d starts (or steps) at this time; at most sim.duration"});
  }

  /// The first field outside its declared range, named "<prefix>.<field>", or nullopt.
  [[nodiscard]] std::optional<ValidationError> check(std::string_view prefix = "reference") const;
  /// check()'s message.
  [[nodiscard]] std::optional<std::string> validate(const std::string& prefix = "reference") const;
  bool operator==(const ReferenceParameters&) const = default;
};

}  // namespace seaforce
