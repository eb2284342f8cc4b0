#include "seaforce/identification/log_plausibility.hpp"

#include <algorithm>
#include <cmath>

#include "seaforce/core/validation.hpp"

namespace seaforce {

namespace {

constexpr std::size_t kRowsShown = 5;

double command_limit(const Scenario& scenario) {
  return kCommandLimitFactor *
         std::max(scenario.plant.motor_torque_limit, scenario.controller.torque_limit());
}

}  // namespace

std::vector<ImplausibleRow> implausible_rows(const Scenario& scenario, const LoggedRun& log) {
  const double torque_bound = command_limit(scenario);
  const double step_bound = kMaxAngularVelocity * scenario.sim.control_period();
  std::vector<ImplausibleRow> rows;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (!(std::fabs(log.tau_m[i]) <= torque_bound)) {
      rows.push_back({i, "tau_m", log.tau_m[i], torque_bound, false});
    }
    if (i == 0) continue;
    for (const auto& [name, angle] : {std::pair{std::string_view("theta_m"), &log.theta_m},
                                      std::pair{std::string_view("theta_h"), &log.theta_h}}) {
      if (!(std::fabs((*angle)[i] - (*angle)[i - 1]) <= step_bound)) {
        rows.push_back({i, name, (*angle)[i], step_bound, true});
      }
    }
  }
  return rows;
}

std::string describe_implausible_rows(const std::vector<ImplausibleRow>& rows,
                                      std::size_t log_rows) {
  std::string text = std::to_string(rows.size()) + " implausible row" +
                     (rows.size() == 1 ? "" : "s") + " of " + std::to_string(log_rows) +
                     " refused:";
  for (std::size_t k = 0; k < rows.size() && k < kRowsShown; ++k) {
    const ImplausibleRow& r = rows[k];
    text += (k == 0 ? " row " : "; row ") + std::to_string(r.row) + " " + std::string(r.quantity) +
            " = " + format_number(r.value);
    if (r.jump) {
      text += " rad, a step of more than " + format_number(r.limit) + " rad from row " +
              std::to_string(r.row - 1) + " (faster than " + format_number(kMaxAngularVelocity) +
              " rad/s)";
    } else {
      text += " Nm, beyond +-" + format_number(r.limit) + " Nm (" +
              format_number(kCommandLimitFactor) + " x the torque limit)";
    }
  }
  if (rows.size() > kRowsShown) {
    text += "; and " + std::to_string(rows.size() - kRowsShown) + " more";
  }
  return text;
}

}  // namespace seaforce
