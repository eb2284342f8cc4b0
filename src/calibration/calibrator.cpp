#include "seaforce/calibration/calibrator.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/experiment_measures.hpp"
#include "seaforce/sim/run_metrics.hpp"

namespace seaforce {
namespace {

/// What one run gives the targets that read it.
struct RunOutcome {
  RunMetrics metrics;
  double reaching_time = kNaN;  ///< [s]; NaN unless a step reference
  std::string failure;          ///< why the run gives no values; empty when it does
};

RunOutcome measure(const Scenario& scenario, double settle_time) {
  RunOutcome out;
  const SimulationResult r = simulate(scenario);
  if (const auto bad = describe_non_finite(r.trace)) {
    out.failure = "non-finite value: " + *bad;
    return out;
  }
  out.metrics = settled_run_metrics(r.scenario, r.trace, settle_time);
  if (out.metrics.divergence.diverged) {
    out.failure = "the run diverged at t = " + format_number(out.metrics.divergence.time) + " s";
    return out;
  }
  if (scenario.reference.kind == ReferenceKind::kStep) {
    out.reaching_time = surface_reaching_time(r.trace, scenario.reference.start_time,
                                              surface_reaching_band(scenario));
  }
  return out;
}

/// The target's value from its run, or why there is none.
double target_value(const CalibrationTarget& t, const RunOutcome& run, std::string& failure) {
  if (!run.failure.empty()) {
    failure = run.failure;
    return kNaN;
  }
  const PeriodicErrorStatistics& p = run.metrics.periodic;
  if (info(t.metric).periodic && p.periods == 0) {
    failure = "no whole reference period after settle_time";
    return kNaN;
  }
  double value = kNaN;
  switch (t.metric) {
    case TargetMetric::kRmsMean:
      value = p.rms_mean;
      break;
    case TargetMetric::kMaxMean:
      value = p.max_mean;
      break;
    case TargetMetric::kRmsStd:
      value = p.rms_std;
      break;
    case TargetMetric::kMaxStd:
      value = p.max_std;
      break;
    case TargetMetric::kSurfaceReachingTime:
      value = run.reaching_time;
      break;
  }
  if (!std::isfinite(value)) failure = std::string(to_string(t.metric)) + " is not finite";
  return value;
}

}  // namespace

Scenario Calibrator::scenario(std::size_t target, std::span<const double> values) const {
  if (!values.empty() && values.size() != spec_.parameters.size()) {
    throw ConfigError("calibration: " + std::to_string(values.size()) + " values for " +
                      std::to_string(spec_.parameters.size()) + " parameters");
  }
  if (target >= spec_.targets.size()) {
    throw ConfigError("calibration: no target " + std::to_string(target) + " of " +
                      std::to_string(spec_.targets.size()));
  }
  const Run& run = runs_[target_run_[target]];
  ScenarioBuilder b = bases_[run.config];
  for (std::size_t j = 0; j < values.size(); ++j) {
    b.set(spec_.parameters[j].path, format_number(values[j]), "calibration parameter");
  }
  for (const std::string& o : run.overrides) b.apply_override(o);
  return b.build();
}

TargetValues Calibrator::evaluate(std::span<const double> values,
                                  const std::vector<bool>& include) const {
  const std::size_t n = spec_.targets.size();
  if (include.size() != n) {
    throw ConfigError("calibration: include has " + std::to_string(include.size()) +
                      " entries for " + std::to_string(n) + " targets");
  }
  if (!values.empty() && values.size() != spec_.parameters.size()) {
    throw ConfigError("calibration: " + std::to_string(values.size()) + " values for " +
                      std::to_string(spec_.parameters.size()) + " parameters");
  }
  std::vector<std::size_t> wanted;  // runs, each once
  std::vector<std::size_t> first_target(runs_.size(), n);
  for (std::size_t t = 0; t < n; ++t) {
    if (!include[t]) continue;
    if (first_target[target_run_[t]] == n) {
      first_target[target_run_[t]] = t;
      wanted.push_back(target_run_[t]);
    }
  }
  std::vector<RunOutcome> outcomes(runs_.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next.fetch_add(1); k < wanted.size(); k = next.fetch_add(1)) {
      const std::size_t run = wanted[k];
      const std::size_t t = first_target[run];
      try {
        outcomes[run] = measure(scenario(t, values), runs_[run].settle_time);
      } catch (const std::exception& e) {  // a value the scenario rejects (a cross-field rule)
        outcomes[run].failure = e.what();
      }
    }
  };
  const unsigned threads = std::clamp<unsigned>(
      spec_.threads, 1u, static_cast<unsigned>(std::max<std::size_t>(wanted.size(), 1)));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();

  TargetValues out{std::vector<double>(n, kNaN), std::vector<std::string>(n)};
  for (std::size_t t = 0; t < n; ++t) {
    if (include[t])
      out.values[t] = target_value(spec_.targets[t], outcomes[target_run_[t]], out.failures[t]);
  }
  return out;
}

double Calibrator::cost(const TargetValues& values) const {
  double sum = 0.0;
  for (std::size_t t = 0; t < spec_.targets.size(); ++t) {
    const CalibrationTarget& target = spec_.targets[t];
    if (target.role != TargetRole::kFit) continue;
    const double r = target.weight * (values.values[t] - target.paper) / target.effective_scale();
    if (!std::isfinite(r)) return kNaN;
    sum += r * r;
  }
  return sum;
}

}  // namespace seaforce
