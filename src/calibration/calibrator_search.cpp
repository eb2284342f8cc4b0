// Calibrator::run(): the shipped model, the NLopt search from each start, the fitted model.

#include <cmath>
#include <nlopt.hpp>

#include "seaforce/calibration/calibrator.hpp"
#include "seaforce/core/portable_random.hpp"

namespace seaforce {
namespace {

/// BOBYQA's initial trust-region radius, Sbplx's initial step, on the unit box [-].
constexpr double kInitialStep = 0.15;
/// Convergence in the unit box: steps below this are not worth an evaluation [-].
constexpr double kUnitTolerance = 1.0e-4;

struct Search {
  const Calibrator* calibrator = nullptr;
  const std::function<void(const CalibrationEvaluation&)>* on_evaluation = nullptr;
  std::vector<bool> fit_targets;
  CalibrationResult* result = nullptr;
  std::size_t start = 0;
  std::vector<double> start_unit;    ///< where this start begins, on the unit box
  std::vector<double> start_values;  ///< the same in the fields' units, exactly as given
  double best = kNaN;
};

double objective(const std::vector<double>& unit, std::vector<double>& /*gradient*/, void* data) {
  Search& s = *static_cast<Search*>(data);
  const CalibrationSpec& spec = s.calibrator->spec();
  CalibrationEvaluation e;
  e.index = s.result->evaluations.size();
  e.start = s.start;
  // The start exactly as given: the unit mapping does not round-trip to the last bit.
  if (unit == s.start_unit) {
    e.values = s.start_values;
  } else {
    for (std::size_t j = 0; j < unit.size(); ++j) {
      e.values.push_back(spec.parameters[j].from_unit(unit[j]));
    }
  }
  e.targets = s.calibrator->evaluate(e.values, s.fit_targets);
  e.cost = s.calibrator->cost(e.targets);
  if (std::isfinite(e.cost) && !(e.cost >= s.best)) s.best = e.cost;
  const auto& evaluations = s.result->evaluations;
  const bool overall_best =
      std::isfinite(e.cost) && (!s.result->best || e.cost < evaluations[*s.result->best].cost);
  if (overall_best) s.result->best = e.index;
  e.best_cost_so_far =
      s.result->best ? (overall_best ? e.cost : evaluations[*s.result->best].cost) : kNaN;
  s.result->evaluations.push_back(e);
  if (*s.on_evaluation) (*s.on_evaluation)(s.result->evaluations.back());
  return std::isfinite(e.cost) ? e.cost : kInfeasibleCost;
}

std::string run_start(Search& search, std::vector<double> unit, std::size_t budget) {
  const CalibrationSpec& spec = search.calibrator->spec();
  const auto n = static_cast<unsigned>(spec.parameters.size());
  nlopt::opt opt(
      spec.optimizer == CalibrationOptimizer::kBobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective, &search);
  opt.set_xtol_abs(kUnitTolerance);
  opt.set_initial_step(kInitialStep);
  // The start itself first: BOBYQA moves a start closer than its trust radius to a bound before
  // evaluating anything, and the start (the shipped values, for the first) must be on record.
  std::vector<double> none;
  (void)objective(unit, none, &search);
  opt.set_maxeval(static_cast<int>(budget - 1));
  double value = 0.0;
  try {
    return nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(unit, value)));
  } catch (const nlopt::roundoff_limited&) {
    return "ROUNDOFF_LIMITED";  // the best point so far stands
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (const std::exception& e) {
    return std::string("FAILURE: ") + e.what();
  }
}

double relative_error(double value, double paper) {
  return std::isfinite(value) ? (value - paper) / std::fabs(paper) : kNaN;
}

}  // namespace

CalibrationResult Calibrator::run(
    const std::function<void(const CalibrationEvaluation&)>& on_evaluation) const {
  const std::size_t targets = spec_.targets.size(), n = spec_.parameters.size();
  CalibrationResult result;
  result.shipped = shipped_;
  for (const CalibrationParameter& p : spec_.parameters) result.start.push_back(p.start);

  Search search;
  search.calibrator = this;
  search.on_evaluation = &on_evaluation;
  search.fit_targets.assign(targets, false);
  search.result = &result;
  for (std::size_t t = 0; t < targets; ++t) {
    search.fit_targets[t] = spec_.targets[t].role == TargetRole::kFit;
  }
  SplitMix64 draws(spec_.seed.value_or(0));
  for (std::size_t k = 0; k < spec_.starts; ++k) {
    std::vector<double> unit(n);
    for (std::size_t j = 0; j < n; ++j) {
      unit[j] = k == 0 ? spec_.parameters[j].to_unit(spec_.parameters[j].start) : draws.uniform();
    }
    // The first start takes what the division leaves over.
    const std::size_t budget =
        spec_.budget / spec_.starts + (k == 0 ? spec_.budget % spec_.starts : 0);
    StartOutcome outcome;
    for (std::size_t j = 0; j < n; ++j) {
      outcome.from.push_back(k == 0 ? spec_.parameters[j].start
                                    : spec_.parameters[j].from_unit(unit[j]));
    }
    search.start = k;
    search.start_unit = unit;
    search.start_values = outcome.from;
    search.best = kNaN;
    const std::size_t before = result.evaluations.size();
    outcome.termination = run_start(search, unit, budget);
    outcome.evaluations = result.evaluations.size() - before;
    outcome.best_cost = search.best;
    result.starts.push_back(std::move(outcome));
  }

  const std::vector<bool> all(targets, true);
  const TargetValues before = evaluate({}, all);
  result.cost_before = cost(before);
  result.targets.resize(targets);
  for (std::size_t t = 0; t < targets; ++t) {
    TargetOutcome& o = result.targets[t];
    o.before = before.values[t];
    o.failure_before = before.failures[t];
    o.relative_error_before = relative_error(o.before, spec_.targets[t].paper);
  }
  if (!result.best) {
    result.failure = "no evaluation of the " + std::to_string(result.evaluations.size()) +
                     " had a finite value for every fit target";
    for (const CalibrationEvaluation& e : result.evaluations) {
      for (std::size_t t = 0; t < targets; ++t) {
        if (!e.targets.failures[t].empty()) {
          result.failure += "; the first: " + spec_.targets[t].id + ": " + e.targets.failures[t];
          return result;
        }
      }
    }
    return result;
  }
  result.fitted = result.evaluations[*result.best].values;
  const TargetValues after = evaluate(result.fitted, all);
  result.cost_after = cost(after);
  for (std::size_t t = 0; t < targets; ++t) {
    TargetOutcome& o = result.targets[t];
    o.after = after.values[t];
    o.failure_after = after.failures[t];
    o.relative_error_after = relative_error(o.after, spec_.targets[t].paper);
    if (!o.failure_after.empty() && result.failure.empty()) {
      result.failure = "with the fitted values, " + spec_.targets[t].id + " (" +
                       std::string(to_string(spec_.targets[t].role)) +
                       ") has no value: " + o.failure_after;
    }
  }
  result.ok = result.failure.empty() && std::isfinite(result.cost_after);
  if (!result.ok && result.failure.empty()) result.failure = "the fitted cost is not finite";
  return result;
}

}  // namespace seaforce
