#pragma once
/// A field a tuner may move, and the box it moves in: `dotted.key=LO:HI[:log]`, e.g.
/// `controller.boundary_layer=5:40` or `controller.resonator.gain=0.01:0.4:log`. The optimiser
/// works on the unit interval of each parameter, mapped linearly onto [LO, HI] or, with `:log`,
/// geometrically (for gains that span decades; LO > 0).
///
///   TunedParameter p = parse_tuned_parameter("controller.boundary_layer=5:40");
///   double v = p.from_unit(0.5);   // 22.5

#include <string>
#include <string_view>

namespace seaforce {

struct TunedParameter {
  std::string spec;    ///< the text as given, for messages
  std::string key;     ///< a real-valued field (config/field_table.hpp)
  double lower = 0.0;  ///< LO, in the field's unit
  double upper = 0.0;  ///< HI > LO
  bool log = false;    ///< search geometrically

  /// [0, 1] -> [lower, upper] (clamped).
  [[nodiscard]] double from_unit(double u) const noexcept;
  /// [lower, upper] -> [0, 1] (clamped).
  [[nodiscard]] double to_unit(double value) const noexcept;
};

/// Throws ConfigError naming the spec: an unknown key (with the closest name), a field that is
/// not a real number, a malformed or empty range, LO >= HI, LO <= 0 with :log.
[[nodiscard]] TunedParameter parse_tuned_parameter(std::string_view spec);

}  // namespace seaforce
