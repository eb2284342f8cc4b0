#pragma once
/// The plan of a sweep: which scenarios to run, in which order. A sweep runs a base scenario for
/// every controller listed, at every point of a parameter grid (parameter_grid.hpp) and, with a
/// Monte Carlo count N, for N perturbed plants at each point (perturbation.hpp).
///
/// Runs are numbered 0 .. runs() - 1 in the order controller (as listed), grid point (first
/// parameter slowest), sample; run i's scenario depends on the plan and i alone (a draw depends
/// only on the seed, the sample and the field), so any subset of the runs, on any thread or
/// machine, gives the same rows as the whole sweep (shard.hpp).
///
/// How a run's scenario is built: the base, then controller.kind, then every override, then the
/// grid point's values (as if they were further overrides), then the nominal-model rule and
/// validation (ScenarioBuilder). A swept plant.X therefore moves controller.nominal.X with it
/// unless the base or an override pins the nominal value. A perturbation, in contrast, changes
/// the resolved scenario: the controller keeps the nominal model of the unperturbed point.
///
///   ScenarioBuilder base;
///   base.merge_file("configs/sine_hold_release.yaml");
///   SweepSpec spec;
///   spec.controllers = {"ila", "ilar"};
///   spec.parameters = {"human.stiffness=10:1000:3:log"};
///   const SweepPlan plan(base, spec);   // every scenario validated; throws ConfigError
///   plan.layout().runs();               // 6
///   Scenario s = plan.scenario(4);      // ilar at human.stiffness = 100

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sweep/parameter_grid.hpp"
#include "seaforce/sweep/perturbation.hpp"

namespace seaforce {

/// What to sweep, as a user writes it (the options of `seaforce sweep`).
struct SweepSpec {
  /// Controller kinds to run; empty: the base scenario's own controller.kind.
  std::vector<std::string> controllers;
  /// "dotted.key=value", applied after controller.kind (never controller.kind itself when
  /// controllers is not empty).
  std::vector<std::string> overrides;
  /// "dotted.key=START:STOP:N[:log]" (parse_parameter_range()).
  std::vector<std::string> parameters;
  /// Perturbed samples per controller and grid point; 0: no Monte Carlo (one unperturbed run).
  std::size_t monte_carlo = 0;
  /// "dotted.key=REL%" (parse_perturbation()); needed with monte_carlo > 0, refused without.
  std::vector<std::string> perturbations;
  PerturbationDistribution distribution = PerturbationDistribution::kUniform;
  std::uint64_t seed = 1;
};

inline constexpr std::size_t kMaxSweepSamples = 100000;
inline constexpr std::size_t kMaxSweepRuns = 1000000;

/// Where a run sits in the sweep.
struct SweepRunIndex {
  std::size_t controller = 0;  ///< index into SweepLayout::controllers
  std::size_t grid_point = 0;  ///< index into SweepLayout::grid
  std::size_t sample = 0;      ///< Monte Carlo sample (0 without)
};

/// The shape of a sweep without its scenarios: enough to number, label and tabulate its runs.
struct SweepLayout {
  std::vector<std::string> controllers;  ///< kinds, in run order
  SweepGrid grid{std::vector<ParameterRange>{}};
  std::size_t monte_carlo = 0;  ///< 0: no Monte Carlo
  std::vector<Perturbation> perturbations;
  PerturbationDistribution distribution = PerturbationDistribution::kUniform;
  std::uint64_t seed = 1;
  std::vector<std::string> metrics;  ///< the summary metrics of every run (run_summary.hpp)

  [[nodiscard]] bool is_monte_carlo() const noexcept { return monte_carlo > 0; }
  /// Runs per controller and grid point: the Monte Carlo count, or 1.
  [[nodiscard]] std::size_t samples() const noexcept { return monte_carlo == 0 ? 1 : monte_carlo; }
  [[nodiscard]] std::size_t runs() const noexcept {
    return controllers.size() * grid.size() * samples();
  }
  /// Run i < runs() in the order controller, grid point, sample.
  [[nodiscard]] SweepRunIndex locate(std::size_t run) const noexcept;
  /// The index of a metric in metrics, or metrics.size() when it has none of that name.
  [[nodiscard]] std::size_t metric_index(std::string_view name) const noexcept;
  /// "ilar controller.psi=0.9 sample 3": which run a message is about.
  [[nodiscard]] std::string run_label(std::size_t run) const;
};

class SweepPlan {
 public:
  /// Parses the spec, builds and validates every run's scenario (throws ConfigError naming the
  /// option, the run and the problem before anything runs).
  SweepPlan(const ScenarioBuilder& base, const SweepSpec& spec);

  [[nodiscard]] const SweepLayout& layout() const noexcept { return layout_; }
  [[nodiscard]] std::size_t runs() const noexcept { return layout_.runs(); }
  /// The resolved scenario of a controller at a grid point, before any perturbation.
  [[nodiscard]] const Scenario& point_scenario(std::size_t controller,
                                               std::size_t grid_point) const;
  /// The values of the perturbed fields in run i, one per layout().perturbations.
  [[nodiscard]] std::vector<double> perturbed_values(std::size_t run) const;
  /// The scenario of run i < runs(): its point's scenario with the perturbations applied.
  [[nodiscard]] Scenario scenario(std::size_t run) const;
  /// Things worth saying that are not errors (a perturbed field at 0), one line each.
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  /// FNV-1a of everything that decides the runs (every point's scenario as YAML, the layout):
  /// parts of the same sweep have the same fingerprint.
  [[nodiscard]] std::uint64_t fingerprint() const noexcept { return fingerprint_; }

 private:
  SweepLayout layout_;
  std::vector<Scenario> points_;  ///< controller-major, one per (controller, grid point)
  std::vector<std::string> warnings_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace seaforce
