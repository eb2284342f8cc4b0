#pragma once
/// The Monte Carlo options that `sweep` and `tune` share, registered and read in one place:
///   --monte-carlo N          perturbed samples (needs --perturb)
///   --perturb key=REL%       repeatable (sweep/perturbation.hpp)
///   --distribution uniform|normal
///   --seed S
///
///   auto options = std::make_shared<Options>();            // holding a MonteCarloOptions
///   add_monte_carlo_options(*cmd, options->monte_carlo, "controller and grid point");
///   apply_monte_carlo_options(options->monte_carlo, spec);  // into a SweepSpec

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "seaforce/sweep/sweep_plan.hpp"

namespace seaforce::cli {

struct MonteCarloOptions {
  std::size_t samples = 0;  ///< --monte-carlo; 0: no Monte Carlo
  std::vector<std::string> perturb;
  std::string distribution = "uniform";
  std::uint64_t seed = 1;
};

/// Adds the four options; `per` says what each set of samples belongs to, for --help.
void add_monte_carlo_options(CLI::App& command, MonteCarloOptions& options, const std::string& per);

/// Sets spec.monte_carlo, perturbations, distribution and seed; throws ConfigError naming
/// --distribution for an unknown distribution (the plan checks the rest).
void apply_monte_carlo_options(const MonteCarloOptions& options, SweepSpec& spec);

}  // namespace seaforce::cli
