#include "seaforce/tune/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <stdexcept>
#include <utility>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/analytic_limits.hpp"
#include "seaforce/sweep/run_summary.hpp"
#include "seaforce/sweep/sweep.hpp"
#include "seaforce/sweep/sweep_plan.hpp"

namespace seaforce {
namespace {

// Penalties of infeasible candidates, far above any metric, ordered by how far from feasible.
constexpr double kLimitPenalty = 1.0e6;
constexpr double kDivergencePenalty = 2.0e6;
constexpr double kAnalyticPenalty = 3.0e6;
constexpr double kInvalidPenalty = 4.0e6;
constexpr double kInitialStep = 0.3;  // CMA-ES sigma0 on the unit box
constexpr std::size_t kMaxBudget = 100000;

// The usual CMA-ES lambda, and at least the six individuals that give pagmo's CMA-ES (which
// needs five) a usable first generation in one dimension.
std::size_t population_size(std::size_t parameters) {
  const auto usual =
      4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(parameters))));
  return std::max<std::size_t>(usual, 6);
}

// The value the optimiser ranks: the objective, oriented so that lower is better, or a penalty.
double ranked_value(const CandidateOutcome& c, bool higher_is_better) {
  if (c.feasible) return higher_is_better ? -c.objective : c.objective;
  if (!c.simulated) {
    return c.infeasible_reason.rfind("configuration", 0) == 0 ? kInvalidPenalty : kAnalyticPenalty;
  }
  if (c.diverged > 0) {
    return kDivergencePenalty + static_cast<double>(c.diverged) / static_cast<double>(c.samples);
  }
  return kLimitPenalty + std::min(c.limit_violation, 1.0e5);
}

// The values, in the fields' units, of a point of the unit box.
std::vector<double> values_of(const Tuner& tuner, const pagmo::vector_double& unit) {
  const std::vector<TunedParameter>& p = tuner.parameters();
  std::vector<double> values(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) values[i] = p[i].from_unit(unit[i]);
  return values;
}

struct SearchLog {
  const Tuner* tuner = nullptr;
  std::vector<TuneEvaluation>* evaluations = nullptr;
  const std::function<void(const TuneEvaluation&)>* on_evaluation = nullptr;
  double best = kNaN;

  double record(CandidateOutcome outcome) {
    TuneEvaluation e;
    e.index = evaluations->size();
    if (outcome.feasible) {
      const bool better =
          tuner->higher_is_better() ? !(outcome.objective <= best) : !(outcome.objective >= best);
      if (std::isnan(best) || better) best = outcome.objective;
    }
    e.best_so_far = best;
    e.outcome = std::move(outcome);
    const double ranked = ranked_value(e.outcome, tuner->higher_is_better());
    evaluations->push_back(e);
    if (*on_evaluation) (*on_evaluation)(evaluations->back());
    return ranked;
  }
};

// pagmo's user-defined problem: the unit box, one objective, each candidate evaluated at once.
struct UnitBoxProblem {
  SearchLog* log = nullptr;
  std::size_t dimension = 1;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& unit) const {
    return {
        log->record(log->tuner->evaluate(values_of(*log->tuner, unit), log->tuner->spec().seed))};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

// Thrown by ReplayProblem once the next generation has been drawn in full: it ends that replay,
// whose population is discarded.
struct GenerationDrawn {};

// One replay of the search for run_batched(): the candidates already evaluated get their recorded
// values back, in the order the search asks for them (the same order, since the search depends
// only on its seed and those values); the first unknown generation is collected. Its members
// are drawn before any of them is evaluated, so the placeholders returned until the generation
// is complete are never used.
struct Replay {
  const Tuner* tuner = nullptr;
  const std::vector<TuneEvaluation>* known = nullptr;
  std::size_t calls = 0;
  std::vector<std::vector<double>> drawn;

  double fitness(std::vector<double> values) {
    const std::size_t k = calls++;
    if (k < known->size()) {
      const CandidateOutcome& c = (*known)[k].outcome;
      if (c.values != values) {
        throw std::logic_error("tune: the replayed search drew candidate " + std::to_string(k) +
                               " differently");
      }
      return ranked_value(c, tuner->higher_is_better());
    }
    drawn.push_back(std::move(values));
    if (drawn.size() == tuner->population()) throw GenerationDrawn{};
    return 0.0;
  }
};

struct ReplayProblem {
  Replay* replay = nullptr;
  std::size_t dimension = 1;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& unit) const {
    return {replay->fitness(values_of(*replay->tuner, unit))};
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
};

// The search on a problem whose fitness evaluates (or replays) each candidate as it is asked
// for: the configured gains are the first individual, the population seed draws the rest of the
// first generation, then CMA-ES evolves it.
void search(const Tuner& tuner, const pagmo::problem& problem) {
  const std::vector<TunedParameter>& p = tuner.parameters();
  const auto seed = static_cast<unsigned>(tuner.spec().seed & 0xffffffffu);
  pagmo::population population(problem, 0u, seed);
  pagmo::vector_double start_unit(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) start_unit[i] = p[i].to_unit(tuner.start()[i]);
  population.push_back(start_unit);
  while (population.size() < tuner.population()) {
    population.push_back(population.random_decision_vector());
  }
  const pagmo::cmaes cmaes(static_cast<unsigned>(tuner.generations()), -1, -1, -1, -1, kInitialStep,
                           1e-9, 1e-9, false, true, seed);
  (void)cmaes.evolve(population);
}

std::optional<std::size_t> best_feasible(const std::vector<TuneEvaluation>& evaluations,
                                         bool higher_is_better) {
  std::optional<std::size_t> best;
  for (const TuneEvaluation& e : evaluations) {
    if (!e.outcome.feasible) continue;
    if (!best) {
      best = e.index;
      continue;
    }
    const double b = evaluations[*best].outcome.objective;
    if (higher_is_better ? e.outcome.objective > b : e.outcome.objective < b) best = e.index;
  }
  return best;
}

std::vector<CandidateOutcome> checked_batch(const BatchEvaluation& evaluate_batch,
                                            const std::vector<std::vector<double>>& candidates,
                                            std::uint64_t seed) {
  std::vector<CandidateOutcome> outcomes = evaluate_batch(candidates, seed);
  if (outcomes.size() != candidates.size()) {
    throw std::runtime_error("tune: a batch of " + std::to_string(candidates.size()) +
                             " candidates returned " + std::to_string(outcomes.size()) +
                             " outcomes");
  }
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].values != candidates[i]) {
      throw std::runtime_error("tune: outcome " + std::to_string(i) +
                               " of a batch is not that of its candidate");
    }
  }
  return outcomes;
}

}  // namespace

Tuner::Tuner(const ScenarioBuilder& base, TuneSpec spec) : base_(base), spec_(std::move(spec)) {
  if (spec_.parameters.empty()) {
    throw ConfigError(
        "--param: give at least one field to tune, e.g. controller.boundary_layer=5:40");
  }
  for (const std::string& text : spec_.parameters) {
    TunedParameter p = parse_tuned_parameter(text);
    for (const TunedParameter& q : parameters_) {
      if (q.key == p.key) throw ConfigError("--param '" + text + "': " + p.key + " is tuned twice");
    }
    for (const std::string& perturbed : spec_.perturbations) {
      if (parse_perturbation(perturbed).key == p.key) {
        throw ConfigError("--param '" + text + "': " + p.key +
                          " is also perturbed by --perturb: tune another field");
      }
    }
    parameters_.push_back(std::move(p));
  }
  for (const std::string& text : spec_.limits) limits_.push_back(parse_metric_limit(text));
  if (spec_.monte_carlo > 0 && spec_.held_out_seed == spec_.seed) {
    throw ConfigError(
        "--held-out-seed " + std::to_string(spec_.held_out_seed) +
        " equals --seed: the held-out samples must be independent of the training ones");
  }
  const std::size_t lambda = population();
  if (spec_.budget < 2 * lambda || spec_.budget > kMaxBudget) {
    throw ConfigError("--budget " + std::to_string(spec_.budget) + " is out of range: allowed " +
                      std::to_string(2 * lambda) + " (two CMA-ES generations of " +
                      std::to_string(lambda) + ") to " + std::to_string(kMaxBudget));
  }

  // The start: the configured values, which must be numbers inside the bounds.
  std::vector<double> nothing;
  const Scenario configured = scenario_at(nothing);
  for (const TunedParameter& p : parameters_) {
    const double v = get_number_field(configured, p.key);
    if (!std::isfinite(v)) {
      throw ConfigError("--param '" + p.spec + "': the start value of " + p.key + " is " +
                        get_field(configured, p.key) + ", not a number: give one with --set");
    }
    if (v < p.lower || v > p.upper) {
      throw ConfigError("--param '" + p.spec + "': the start value " + p.key + " = " +
                        format_number(v) + " is outside [" + format_number(p.lower) + ", " +
                        format_number(p.upper) + "]: widen the range or --set another start");
    }
    start_.push_back(v);
  }
  // Both ends of every range must be valid values of their field.
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    for (const double end : {parameters_[i].lower, parameters_[i].upper}) {
      std::vector<double> values = start_;
      values[i] = end;
      try {
        (void)scenario_at(values);
      } catch (const ConfigError& e) {
        throw ConfigError("--param '" + parameters_[i].spec + "': " + format_number(end) +
                          " is not allowed: " + e.what());
      }
    }
  }

  SweepSpec sweep;
  if (!spec_.controller.empty()) sweep.controllers = {spec_.controller};
  sweep.overrides = spec_.overrides;
  sweep.monte_carlo = spec_.monte_carlo;
  sweep.perturbations = spec_.perturbations;
  sweep.distribution = spec_.distribution;
  sweep.seed = spec_.seed;
  const SweepPlan plan(base_, sweep);
  const std::vector<std::string>& metrics = plan.layout().metrics;
  const auto known = [&](const std::string& name, const std::string& option) {
    if (std::find(metrics.begin(), metrics.end(), name) != metrics.end()) return;
    std::string names;
    for (const std::string& m : metrics) names += (names.empty() ? "" : ", ") + m;
    throw ConfigError(option + ": unknown metric '" + name +
                      "' for this scenario; one of: " + names);
  };
  known(spec_.metric, "--metric '" + spec_.metric + "'");
  for (const MetricLimit& l : limits_) known(l.metric, "--limit '" + l.spec + "'");
  higher_is_better_ = seaforce::higher_is_better(spec_.metric);
}

std::uint64_t Tuner::held_out_seed() const noexcept {
  return spec_.held_out_seed == 0 ? spec_.seed + 1 : spec_.held_out_seed;
}
std::size_t Tuner::population() const noexcept {
  return population_size(std::max<std::size_t>(spec_.parameters.size(), 1));
}
std::size_t Tuner::generations() const noexcept {
  return (spec_.budget - population()) / population();
}

Scenario Tuner::scenario_at(std::span<const double> values) const {
  ScenarioBuilder b = base_;
  if (!spec_.controller.empty()) b.set("controller.kind", spec_.controller, "--controller");
  for (const std::string& assignment : spec_.overrides) b.apply_override(assignment);
  for (std::size_t i = 0; i < values.size(); ++i) {
    b.set(parameters_[i].key, format_number(values[i]), "--param '" + parameters_[i].spec + "'");
  }
  return b.build();
}

SweepSpec Tuner::sweep_at(std::span<const double> values, std::uint64_t seed) const {
  SweepSpec sweep;
  if (!spec_.controller.empty()) sweep.controllers = {spec_.controller};
  sweep.overrides = spec_.overrides;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sweep.overrides.push_back(parameters_[i].key + "=" + format_number(values[i]));
  }
  sweep.monte_carlo = spec_.monte_carlo;
  sweep.perturbations = spec_.perturbations;
  sweep.distribution = spec_.distribution;
  sweep.seed = seed;
  return sweep;
}

std::size_t Tuner::samples_per_candidate() const noexcept {
  return spec_.monte_carlo > 0 ? spec_.monte_carlo : 1;
}

std::optional<CandidateOutcome> Tuner::rejection(std::span<const double> values, std::uint64_t seed,
                                                 std::optional<SweepPlan>& plan) const {
  CandidateOutcome c;
  c.values.assign(values.begin(), values.end());
  try {
    plan.emplace(base_, sweep_at(values, seed));
  } catch (const ConfigError& e) {
    c.infeasible_reason = std::string("configuration: ") + e.what();
    return c;
  }
  const std::size_t runs = plan->runs();
  for (std::size_t i = 0; i < runs; ++i) {
    if (auto why = analytic_rejection(plan->scenario(i))) {
      c.infeasible_reason =
          "analytic: " + *why + (runs > 1 ? " (sample " + std::to_string(i) + ")" : "");
      return c;
    }
  }
  return std::nullopt;
}

std::optional<CandidateOutcome> Tuner::rejection(std::span<const double> values,
                                                 std::uint64_t seed) const {
  std::optional<SweepPlan> plan;
  return rejection(values, seed, plan);
}

std::vector<SampleOutcome> Tuner::sample_outcomes(const SweepPlan& plan, std::size_t first,
                                                  std::size_t count) const {
  const std::vector<SweepRow> rows = run_sweep(plan, {first, first + count}, spec_.threads);
  const std::size_t metric = plan.layout().metric_index(spec_.metric);
  std::vector<std::size_t> limit_metrics;
  for (const MetricLimit& l : limits_)
    limit_metrics.push_back(plan.layout().metric_index(l.metric));
  std::vector<SampleOutcome> out;
  out.reserve(rows.size());
  for (const SweepRow& row : rows) {
    const RunSummary& s = row.summary;
    SampleOutcome o;
    o.value = s.values[metric];
    o.diverged = s.diverged;
    o.divergence_reason = s.divergence_reason;
    for (const std::size_t k : limit_metrics) o.limit_values.push_back(s.values[k]);
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<SampleOutcome> Tuner::simulate_samples(std::span<const double> values,
                                                   std::uint64_t seed, std::size_t first,
                                                   std::size_t count) const {
  const std::size_t runs = samples_per_candidate();
  if (first > runs || count > runs - first) {
    throw ConfigError("tune: samples " + std::to_string(first) + " to " +
                      std::to_string(first + count) + " of a candidate with " +
                      std::to_string(runs) + " samples");
  }
  const SweepPlan plan(base_, sweep_at(values, seed));
  return sample_outcomes(plan, first, count);
}

CandidateOutcome Tuner::evaluate(std::span<const double> values, std::uint64_t seed) const {
  std::optional<SweepPlan> plan;
  if (auto rejected = rejection(values, seed, plan)) return *rejected;
  return combine(values, sample_outcomes(*plan, 0, plan->runs()));
}

CandidateOutcome Tuner::combine(std::span<const double> values,
                                std::span<const SampleOutcome> samples) const {
  const std::size_t runs = samples_per_candidate();
  if (samples.size() != runs) {
    throw ConfigError("tune: " + std::to_string(samples.size()) +
                      " sample outcomes for a candidate with " + std::to_string(runs));
  }
  CandidateOutcome c;
  c.values.assign(values.begin(), values.end());
  c.simulated = true;
  c.samples = runs;
  std::string diverged_first;
  std::string limit_first;
  for (std::size_t i = 0; i < runs; ++i) {
    const SampleOutcome& s = samples[i];
    if (s.limit_values.size() != limits_.size()) {
      throw ConfigError("tune: sample " + std::to_string(i) + " has " +
                        std::to_string(s.limit_values.size()) + " limit values, the problem " +
                        std::to_string(limits_.size()) + " limits");
    }
    c.sample_values.push_back(s.value);
    const std::string sample = runs > 1 ? "sample " + std::to_string(i) : "the run";
    if (s.diverged) {
      ++c.diverged;
      if (diverged_first.empty()) diverged_first = sample + ": " + s.divergence_reason;
      continue;
    }
    for (std::size_t k = 0; k < limits_.size(); ++k) {
      const MetricLimit& l = limits_[k];
      const double v = s.limit_values[k];
      c.limit_violation += l.violation(v);
      if (!l.holds(v) && limit_first.empty()) {
        limit_first =
            "limit " + l.spec + " broken on " + sample + ": " + l.metric + " = " + format_number(v);
      }
    }
  }
  if (c.diverged > 0) {
    c.infeasible_reason = "diverged on " + std::to_string(c.diverged) + " of " +
                          std::to_string(runs) + " samples (first: " + diverged_first + ")";
    return c;
  }
  // A candidate that only breaks a limit keeps its objective (for the record and the held-out
  // report) but is not feasible.
  c.objective = sample_statistic(c.sample_values, spec_.statistic, higher_is_better_);
  if (!std::isfinite(c.objective)) {
    c.infeasible_reason = spec_.metric + " is not finite on every sample";
  } else {
    c.infeasible_reason = limit_first;
  }
  c.feasible = c.infeasible_reason.empty();
  return c;
}

bool TuneResult::tuned_is_trustworthy() const noexcept {
  return best.has_value() && std::isfinite(held_out_tuned.objective);
}

TuneResult Tuner::run(const std::function<void(const TuneEvaluation&)>& on_evaluation) const {
  TuneResult result;
  result.start = start_;
  result.held_out_seed = held_out_seed();
  result.population = population();
  result.generations = generations();

  SearchLog log{this, &result.evaluations, &on_evaluation, kNaN};
  search(*this, pagmo::problem{UnitBoxProblem{&log, parameters_.size()}});

  result.best = best_feasible(result.evaluations, higher_is_better_);
  result.held_out_start = evaluate(start_, result.held_out_seed);
  if (result.best) {
    result.held_out_tuned =
        evaluate(result.evaluations[*result.best].outcome.values, result.held_out_seed);
  }
  return result;
}

TuneResult Tuner::run_batched(
    const BatchEvaluation& evaluate_batch,
    const std::function<void(const TuneEvaluation&)>& on_evaluation) const {
  TuneResult result;
  result.start = start_;
  result.held_out_seed = held_out_seed();
  result.population = population();
  result.generations = generations();

  SearchLog log{this, &result.evaluations, &on_evaluation, kNaN};
  for (;;) {
    Replay replay{this, &result.evaluations, 0, {}};
    try {
      search(*this, pagmo::problem{ReplayProblem{&replay, parameters_.size()}});
      break;  // the search ended with every candidate it asked for known
    } catch (const GenerationDrawn&) {
    }
    for (CandidateOutcome& c : checked_batch(evaluate_batch, replay.drawn, spec_.seed)) {
      (void)log.record(std::move(c));
    }
  }

  result.best = best_feasible(result.evaluations, higher_is_better_);
  std::vector<std::vector<double>> held_out = {start_};
  if (result.best) held_out.push_back(result.evaluations[*result.best].outcome.values);
  std::vector<CandidateOutcome> outcomes =
      checked_batch(evaluate_batch, held_out, result.held_out_seed);
  result.held_out_start = std::move(outcomes[0]);
  if (result.best) result.held_out_tuned = std::move(outcomes[1]);
  return result;
}

}  // namespace seaforce
