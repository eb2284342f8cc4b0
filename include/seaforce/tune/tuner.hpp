#pragma once
/// Robust tuning in simulation: the gains that minimise a statistic of a sweep metric over a
/// population of Monte Carlo plants and people, judged afterwards on samples the search never
/// saw.
///
/// Every candidate is run on the same samples (common random numbers: a sample's draws depend
/// only on the seed, the sample number and the field, sweep/perturbation.hpp), so two candidates
/// differ by their gains alone and the objective is a deterministic function of them. A
/// candidate is infeasible, and never chosen, when
///   - its configuration is invalid (a value outside a field's range, Scenario::validate());
///   - an analytic check rejects a sample before any simulation (sim/analytic_limits.hpp:
///     the Eq. (17) margin, the ILAR k_r bound);
///   - any sample diverges (sweep/run_summary.hpp's divergence, non-finite values included);
///   - any sample breaks a --limit (tune_objective.hpp).
///
/// The search is pagmo's CMA-ES (libpagmo-dev) on the unit box of the parameters
/// (tuned_parameter.hpp), seeded by the Monte Carlo seed, started from the configured gains
/// (the first individual; the rest of the first generation drawn uniformly): population
/// lambda = max(6, 4 + floor(3 ln n)) for n parameters, sigma0 = 0.3, as many whole generations as
/// the budget holds (budget counts every candidate, analytic rejections included). Infeasible
/// candidates get penalties ordered limit < divergence < analytic < invalid, graded by the
/// limit violation and the share of diverged samples, so the ranking still points towards the
/// feasible set. The samples of one candidate run on `threads`
/// threads; the result does not depend on the thread count.
///
/// Afterwards the start and the best feasible candidate are run on held-out samples: the same
/// Monte Carlo count with a second, independent seed. There a broken limit is reported (the
/// outcome's reason) with the objective; a divergence leaves the objective NaN.
///
///   ScenarioBuilder base;
///   base.merge_file("configs/sine_hold_release.yaml");
///   TuneSpec spec;
///   spec.controller = "ilar";
///   spec.parameters = {"controller.resonator.gain=0:0.4", "controller.boundary_layer=5:40"};
///   spec.monte_carlo = 8;
///   spec.perturbations = {"human.stiffness=50%", "plant.torque_constant=5%"};
///   const Tuner tuner(base, spec);      // validates everything; throws ConfigError
///   TuneResult r = tuner.run();         // r.held_out_tuned.objective < r.held_out_start...
///
/// Elsewhere (another process, a cluster): run_batched() hands each generation's candidates to a
/// BatchEvaluation at once, while the optimiser stays in this process, and gives the result run()
/// gives (the same candidates in the same order) when the batch returns what evaluate() would:
///
///   TuneResult r = tuner.run_batched([&](const std::vector<std::vector<double>>& candidates,
///                                        std::uint64_t seed) {
///     std::vector<CandidateOutcome> out;   // e.g. sent out and gathered in order
///     for (const auto& c : candidates) out.push_back(tuner.evaluate(c, seed));
///     return out;
///   });

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/scenario.hpp"
#include "seaforce/sweep/perturbation.hpp"
#include "seaforce/sweep/sweep_plan.hpp"
#include "seaforce/tune/tune_objective.hpp"
#include "seaforce/tune/tuned_parameter.hpp"

namespace seaforce {

/// A tuning problem as a user writes it (the options of `seaforce tune`).
struct TuneSpec {
  std::string controller;                  ///< controller.kind; empty: the base scenario's
  std::vector<std::string> overrides;      ///< "dotted.key=value", after controller.kind
  std::vector<std::string> parameters;     ///< "dotted.key=LO:HI[:log]", applied after overrides
  std::size_t monte_carlo = 0;             ///< samples per candidate; 0: the unperturbed scenario
  std::vector<std::string> perturbations;  ///< "dotted.key=REL%"
  PerturbationDistribution distribution = PerturbationDistribution::kUniform;
  std::uint64_t seed = 1;  ///< the training samples' seed, and the optimiser's
  /// The held-out samples' seed; 0: seed + 1. Must differ from seed with Monte Carlo.
  std::uint64_t held_out_seed = 0;
  std::string metric = "whole_run.rms";
  TuneStatistic statistic = TuneStatistic::kMean;
  std::vector<std::string> limits;  ///< "metric<=BOUND" / "metric>=BOUND"
  std::size_t budget = 60;          ///< candidates at most, the start included
  unsigned threads = 2;             ///< simulation threads
};

/// One candidate on one set of samples.
struct CandidateOutcome {
  std::vector<double> values;  ///< one per parameter, in the fields' units
  bool feasible = false;
  bool simulated = false;         ///< false when rejected before simulating
  std::string infeasible_reason;  ///< empty when feasible
  /// The statistic [metric unit]: NaN unless every sample was simulated without diverging and
  /// gave a finite metric (a candidate that only breaks a limit has one, and is infeasible).
  double objective = kNaN;
  std::size_t samples = 0;            ///< runs simulated
  std::size_t diverged = 0;           ///< of those
  std::vector<double> sample_values;  ///< the metric per sample (simulated candidates)
  /// Sum over the samples and limits of MetricLimit::violation() [-]: how far a candidate that
  /// breaks a limit is from keeping it (0 when every limit holds).
  double limit_violation = 0.0;
};

/// What a candidate's outcome keeps of one of its Monte Carlo samples: the part of
/// evaluate() that a worker elsewhere computes when a candidate's samples are split
/// (Tuner::simulate_samples(), then Tuner::combine()).
struct SampleOutcome {
  double value = kNaN;  ///< the metric [metric unit]
  bool diverged = false;
  std::string divergence_reason;     ///< "none" unless diverged
  std::vector<double> limit_values;  ///< each limit's metric, in limits() order
};

struct TuneEvaluation {
  std::size_t index = 0;  ///< 0 is the start
  CandidateOutcome outcome;
  double best_so_far = kNaN;  ///< best feasible objective up to and including this one
};

struct TuneResult {
  std::vector<double> start;  ///< the configured values of the parameters
  std::vector<TuneEvaluation> evaluations;
  std::optional<std::size_t> best;  ///< index of the best feasible evaluation
  std::uint64_t held_out_seed = 0;
  CandidateOutcome held_out_start;
  CandidateOutcome held_out_tuned;  ///< only when best is set
  std::size_t population = 0;       ///< CMA-ES lambda
  std::size_t generations = 0;      ///< after the first population

  /// The choice can be used: a feasible candidate was found and it ran on the held-out samples
  /// without diverging, with a finite objective (a broken limit there is reported, not fatal).
  [[nodiscard]] bool tuned_is_trustworthy() const noexcept;
};

/// The candidates of one generation (one vector of parameter values each, in the fields' units)
/// evaluated on the samples of seed: one outcome per candidate, in their order, each equal to
/// what Tuner::evaluate(candidate, seed) returns.
using BatchEvaluation = std::function<std::vector<CandidateOutcome>(
    const std::vector<std::vector<double>>& candidates, std::uint64_t seed)>;

class Tuner {
 public:
  /// Parses and checks the spec against the base (every parameter's bounds and start valid, the
  /// metric and the limits known, the budget enough for two generations); throws ConfigError
  /// naming the option.
  Tuner(const ScenarioBuilder& base, TuneSpec spec);

  [[nodiscard]] const TuneSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const std::vector<TunedParameter>& parameters() const noexcept {
    return parameters_;
  }
  [[nodiscard]] const std::vector<MetricLimit>& limits() const noexcept { return limits_; }
  [[nodiscard]] bool higher_is_better() const noexcept { return higher_is_better_; }
  [[nodiscard]] const std::vector<double>& start() const noexcept { return start_; }
  [[nodiscard]] std::uint64_t held_out_seed() const noexcept;
  [[nodiscard]] std::size_t population() const noexcept;
  [[nodiscard]] std::size_t generations() const noexcept;

  /// The unperturbed scenario with these parameter values (the file, controller, overrides,
  /// values, nominal-model rule, validation). Throws ConfigError for invalid values.
  [[nodiscard]] Scenario scenario_at(std::span<const double> values) const;
  /// One candidate on the samples of `seed`: rejection(), else combine() of simulate_samples()
  /// over all samples.
  [[nodiscard]] CandidateOutcome evaluate(std::span<const double> values, std::uint64_t seed) const;

  // evaluate() in pieces, so that one candidate's samples can run on several machines: the
  // outcome is evaluate()'s whenever the pieces together cover the samples in order.
  /// Samples per candidate: monte_carlo, or 1 (the unperturbed scenario).
  [[nodiscard]] std::size_t samples_per_candidate() const noexcept;
  /// The outcome of a candidate rejected before simulating (an invalid value, an analytic
  /// limit on some sample), or nothing when it has to be simulated.
  [[nodiscard]] std::optional<CandidateOutcome> rejection(std::span<const double> values,
                                                          std::uint64_t seed) const;
  /// Samples [first, first + count) of a candidate that rejection() let through. Throws
  /// ConfigError for an invalid candidate or a range beyond samples_per_candidate().
  [[nodiscard]] std::vector<SampleOutcome> simulate_samples(std::span<const double> values,
                                                            std::uint64_t seed, std::size_t first,
                                                            std::size_t count) const;
  /// The outcome of a simulated candidate from all its samples, in order. Throws ConfigError
  /// unless there are samples_per_candidate() of them with one value per limit.
  [[nodiscard]] CandidateOutcome combine(std::span<const double> values,
                                         std::span<const SampleOutcome> samples) const;
  /// The whole search and the held-out check; on_evaluation sees every candidate as it is done.
  [[nodiscard]] TuneResult run(
      const std::function<void(const TuneEvaluation&)>& on_evaluation = {}) const;
  /// run() with every evaluation done by evaluate_batch, a generation (and then the held-out
  /// start and choice) per call. pagmo's CMA-ES draws a whole generation before it evaluates any
  /// of it but evaluates one candidate at a time, so the search is replayed from its seed for each
  /// generation, with the evaluations known so far, until the next generation has been drawn:
  /// negligible next to the simulations for any budget that fits in a day, but quadratic in the
  /// number of generations. Throws std::runtime_error when a batch returns outcomes of other
  /// candidates or another number of them; an exception of evaluate_batch passes through.
  [[nodiscard]] TuneResult run_batched(
      const BatchEvaluation& evaluate_batch,
      const std::function<void(const TuneEvaluation&)>& on_evaluation = {}) const;

 private:
  /// The candidate's runs: the base with its values as overrides, on the samples of seed.
  [[nodiscard]] SweepSpec sweep_at(std::span<const double> values, std::uint64_t seed) const;
  [[nodiscard]] std::optional<CandidateOutcome> rejection(std::span<const double> values,
                                                          std::uint64_t seed,
                                                          std::optional<SweepPlan>& plan) const;
  [[nodiscard]] std::vector<SampleOutcome> sample_outcomes(const SweepPlan& plan, std::size_t first,
                                                           std::size_t count) const;

  ScenarioBuilder base_;
  TuneSpec spec_;
  std::vector<TunedParameter> parameters_;
  std::vector<MetricLimit> limits_;
  std::vector<double> start_;
  bool higher_is_better_ = false;
};

}  // namespace seaforce
