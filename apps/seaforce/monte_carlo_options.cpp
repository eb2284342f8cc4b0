#include "monte_carlo_options.hpp"

namespace seaforce::cli {

void add_monte_carlo_options(CLI::App& command, MonteCarloOptions& options,
                             const std::string& per) {
  command.add_option("--monte-carlo", options.samples,
                     "Perturbed samples per " + per + " (needs --perturb)");
  command
      .add_option("--perturb", options.perturb,
                  "Perturb a real field by a relative amount around its value, e.g. "
                  "plant.spring_stiffness=5% (repeatable); the controller keeps its nominal model")
      ->take_all()
      ->allow_extra_args(false);
  command.add_option("--distribution", options.distribution,
                     "Perturbation distribution: uniform in +-REL (default) or normal with std "
                     "REL, truncated at 3 std");
  command.add_option("--seed", options.seed, "Seed of the perturbations (default 1)");
}

void apply_monte_carlo_options(const MonteCarloOptions& options, SweepSpec& spec) {
  spec.monte_carlo = options.samples;
  spec.perturbations = options.perturb;
  spec.distribution = parse_distribution(options.distribution);
  spec.seed = options.seed;
}

}  // namespace seaforce::cli
