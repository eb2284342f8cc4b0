#pragma once
/// A scenario field to be estimated, with its bounds and its starting value, named by its path in
/// the field table (config/field_table.hpp), so that identification is not tied to the layout of
/// the structs.
///
///   FittedParameter k = fitted_parameter(scenario, "plant.spring_stiffness=0.5:2");
///   FittedParameter j = fitted_parameter(scenario, "human.inertia");   // the field's own range
///
/// Only numeric plant.* and human.* fields: what the actuator and the person are, which a log can
/// tell. The start is the scenario's value (change it with --set). Without LO:HI the bounds are
/// the field's allowed range (FieldInfo::allowed, which Scenario::validate() states); an open end
/// such as the 0 of "(0, 10]" is replaced by kOpenBoundFraction times the start, so that the
/// solver never tries a value the model rejects.

#include <string>
#include <string_view>

#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// The fraction of the start that stands for an open lower bound of 0.
inline constexpr double kOpenBoundFraction = 1.0e-3;

struct FittedParameter {
  std::string path;      ///< e.g. "plant.spring_stiffness"
  std::string unit;      ///< the field's unit
  double lower = 0.0;    ///< [unit]
  double upper = 0.0;    ///< [unit]
  double initial = 0.0;  ///< the scenario's value [unit]
};

/// Parses "FIELD" or "FIELD=LO:HI". Throws ConfigError naming the field, the value and the allowed
/// range: an unknown or non-numeric field, one outside plant.* and human.*, LO >= HI, a bound
/// (given, or the field's own) that the scenario rejects, or a start outside [LO, HI].
[[nodiscard]] FittedParameter fitted_parameter(const Scenario& scenario, std::string_view spec);

}  // namespace seaforce
