#pragma once
/// A closed-loop simulation recorded the way hardware records it: the command, and the angles
/// the (quantised, noisy) encoders read, not the true ones. What `seaforce identify` is tested
/// on, and a way to try it on a scenario before logging the real actuator.
///
///   LoggedRun log = simulate_logged_run(truth);   // truth: the plant to be recovered
///   write_logged_run_csv("log.csv", log);

#include <filesystem>

#include "seaforce/identification/logged_run.hpp"
#include "seaforce/sim/scenario.hpp"

namespace seaforce {

/// Runs the scenario's whole duration with its controller; the rows hold t, tau_m, the measured
/// theta_m, theta_h, and tau_d. Throws ConfigError for a bad scenario.
[[nodiscard]] LoggedRun simulate_logged_run(const Scenario& scenario);

/// Writes the columns t, tau_m, theta_m, theta_h (and tau_d when present) in the shortest text
/// that reads back to the same double. Throws std::runtime_error naming the file.
void write_logged_run_csv(const std::filesystem::path& file, const LoggedRun& log);

}  // namespace seaforce
