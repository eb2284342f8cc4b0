#pragma once
/// Whether a logged run could have come from the actuator the scenario describes, before it is
/// replayed: a finite but absurd sample (a command of 1e308 Nm among 3,000 sane ones, an encoder
/// that jumps a radian in one period) would otherwise be fitted as if measured, and bias every
/// estimate with an interval that looks tight. A row is implausible when
///   - its command |tau_m| exceeds kCommandLimitFactor x the larger of plant.motor_torque_limit
///     (the drive saturates there) and the controller's torque_limit (no controller commands
///     more): no controller in the loop sent it;
///   - an angle (theta_m, theta_h) moved from the row before faster than kMaxAngularVelocity:
///     a joint worn by a person never turns that fast, an encoder glitch does.
///
///   if (auto refused = implausible_rows(scenario, log); !refused.empty()) ...
///   // identify() throws ConfigError listing them (describe_implausible_rows()).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "seaforce/identification/logged_run.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// A command above this multiple of the actuator's torque limit is no controller's [-].
inline constexpr double kCommandLimitFactor = 10.0;
/// Faster than this, an angle step between two rows is a glitch [rad/s] (about 9,500 rpm;
/// a wearable joint turns at a few rad/s).
inline constexpr double kMaxAngularVelocity = 1000.0;

struct ImplausibleRow {
  std::size_t row = 0;        ///< index into the log (0 = the first data row)
  std::string_view quantity;  ///< "tau_m", "theta_m", "theta_h"
  double value = 0.0;         ///< the logged value [Nm or rad]
  double limit = 0.0;         ///< the bound it broke [Nm, or rad per period for a jump]
  bool jump = false;          ///< the step from the row before broke it, not the value
};

/// Every implausible row of the log, in row order (a row once per quantity).
[[nodiscard]] std::vector<ImplausibleRow> implausible_rows(const Scenario& scenario,
                                                           const LoggedRun& log);

/// "3 implausible rows of 3000 refused: row 1234 tau_m = 1e+308 Nm beyond +-25 Nm (10 x the
/// torque limit); ..." (the first five, then how many more).
[[nodiscard]] std::string describe_implausible_rows(const std::vector<ImplausibleRow>& rows,
                                                    std::size_t log_rows);

}  // namespace seaforce
