#include "seaforce/identification/identification.hpp"

#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "identifiability.hpp"
#include "output_error.hpp"
#include "residual_outliers.hpp"
#include "seaforce/config/field_table.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/core/validation.hpp"
#include "seaforce/identification/log_plausibility.hpp"

namespace seaforce {

namespace {

using identification_detail::OutputError;

// The solver works on u = value / scale, so that an inertia of 4e-4 kg m^2 and a stiffness of
// 10 Nm/rad are both of order one for the trust region and the difference steps.
double scale_of(const FittedParameter& p) {
  if (p.initial != 0.0) return std::fabs(p.initial);
  const double width = p.upper - p.lower;
  return width > 0.0 && width < 1.0 ? width : 1.0;
}

// The difference steps of the Jacobian are not bounded by Ceres: a value is clamped to its
// bounds, so that a parameter at the edge of its allowed range is never tried beyond it (its
// difference there is one-sided; ParameterEstimate::at_bound says so).
struct ScaledResiduals {
  const OutputError* model;
  std::vector<double> scales;
  std::vector<double> lower;
  std::vector<double> upper;
  bool operator()(double const* const* u, double* residuals) const {
    std::vector<double> values(scales.size());
    for (std::size_t i = 0; i < scales.size(); ++i) {
      values[i] = std::clamp(u[i][0] * scales[i], lower[i], upper[i]);
    }
    return model->residuals(values, residuals);
  }
};

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

double spread(const std::vector<double>& x) {
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double sum = 0.0;
  for (const double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

void check_log(const Scenario& scenario, const LoggedRun& log) {
  const double period = scenario.sim.control_period();
  if (std::fabs(log.t.front()) > 0.5 * period) {
    throw ConfigError("the log starts at t = " + format_number(log.t.front()) +
                      " s: the replay starts at rest at t = 0 (cut the log to start at 0)");
  }
  for (std::size_t i = 1; i < log.size(); ++i) {
    const double step = log.t[i] - log.t[i - 1];
    if (std::fabs(step - period) > 1.0e-3 * period) {
      throw ConfigError("sim.control_rate = " + format_number(scenario.sim.control_rate) +
                        " Hz does not match the log: rows " + std::to_string(i - 1) + " and " +
                        std::to_string(i) + " are " + format_number(step) +
                        " s apart, the control period is " + format_number(period) + " s");
    }
  }
}

// Finds the glitches of each predicted signal's residual (residual_outliers.hpp), leaves them out
// of the model's residuals, and weights each signal by the inverse RMS of what is left.
std::vector<ResidualOutlier> exclude_outliers(OutputError& model,
                                              const std::vector<std::vector<double>>& signals,
                                              std::vector<double>& weights) {
  std::vector<ResidualOutlier> outliers;
  for (std::size_t s = 0; s < signals.size(); ++s) {
    const identification_detail::OutlierScan scan = identification_detail::residual_outliers(
        signals[s], model.measured(s), model.resolution(s));
    if (scan.rows.empty()) continue;
    double sum = 0.0;
    std::size_t kept = 0;
    std::size_t next = 0;
    for (std::size_t i = 0; i < signals[s].size(); ++i) {
      const double r = signals[s][i] - model.measured(s)[i];
      if (next < scan.rows.size() && scan.rows[next] == i) {
        ++next;
        model.exclude(s, i);
        outliers.push_back({model.name(s), i, model.measured(s)[i], signals[s][i], scan.spread});
        continue;
      }
      sum += r * r;
      ++kept;
    }
    const double rms_kept = kept > 0 ? std::sqrt(sum / static_cast<double>(kept)) : 0.0;
    if (rms_kept > 0.0 && std::isfinite(rms_kept)) weights[s] = 1.0 / rms_kept;
  }
  return outliers;
}

}  // namespace

std::string_view to_string(IdentificationOutput output) noexcept {
  return output == IdentificationOutput::kAngles ? "angles" : "spring_torque";
}

IdentificationOutput identification_output(std::string_view name) {
  for (const auto o : {IdentificationOutput::kAngles, IdentificationOutput::kSpringTorque}) {
    if (name == to_string(o)) return o;
  }
  throw ConfigError("--output '" + std::string(name) + "': expected one of angles, spring_torque");
}

std::string_view to_string(Identifiability identifiability) noexcept {
  switch (identifiability) {
    case Identifiability::kIdentified:
      return "identified";
    case Identifiability::kNoEffect:
      return "no_effect";
    case Identifiability::kRankDeficient:
      return "rank_deficient";
    case Identifiability::kBelowResolution:
      return "below_resolution";
    case Identifiability::kUncertain:
      return "uncertain";
  }
  return "?";
}

IdentificationResult identify(const Scenario& scenario, const LoggedRun& log,
                              std::span<const FittedParameter> parameters,
                              const IdentificationOptions& options) {
  if (parameters.empty()) throw ConfigError("identify: no parameter to fit (give --param FIELD)");
  check_log(scenario, log);
  if (const auto refused = implausible_rows(scenario, log); !refused.empty()) {
    throw ConfigError("the log: " + describe_implausible_rows(refused, log.size()) +
                      ": no actuator of this scenario produced them, and a replay would fit "
                      "them as measured (remove or repair those rows)");
  }
  OutputError model(scenario, log, parameters, options.output);
  const std::size_t n = parameters.size();
  const std::size_t m = model.residual_count();

  std::vector<double> scales(n);
  std::vector<double> u(n);
  std::vector<double> start(n);
  std::vector<double> lower(n);
  std::vector<double> upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    lower[i] = parameters[i].lower;
    upper[i] = parameters[i].upper;
    scales[i] = scale_of(parameters[i]);
    start[i] = parameters[i].initial;
    u[i] = start[i] / scales[i];
  }

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  auto* cost = new ceres::DynamicNumericDiffCostFunction<ScaledResiduals, ceres::CENTRAL>(
      new ScaledResiduals{&model, scales, lower, upper});
  std::vector<double*> blocks;
  for (std::size_t i = 0; i < n; ++i) {
    cost->AddParameterBlock(1);
    blocks.push_back(&u[i]);
  }
  cost->SetNumResiduals(static_cast<int>(m));
  problem.AddResidualBlock(cost, nullptr, blocks);
  for (std::size_t i = 0; i < n; ++i) {
    problem.SetParameterLowerBound(blocks[i], 0, parameters[i].lower / scales[i]);
    problem.SetParameterUpperBound(blocks[i], 0, parameters[i].upper / scales[i]);
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.logging_type = ceres::SILENT;
  solver.function_tolerance = 1.0e-10;
  solver.parameter_tolerance = 1.0e-10;

  IdentificationResult result;
  result.t = log.t;
  std::vector<std::vector<double>> initial_signals;
  const bool start_runs = model.predict(start, initial_signals);

  // Pass 1: each signal weighted by the inverse spread of its measurement.
  std::vector<double> weights(model.signal_count());
  for (std::size_t s = 0; s < weights.size(); ++s) {
    const double d = spread(model.measured(s));
    weights[s] = d > 0.0 ? 1.0 / d : 1.0;
  }
  model.set_weights(weights);
  // Ceres reports a failed evaluation through glog on stderr; SolverReport carries it instead.
  const int log_level = FLAGS_minloglevel;
  FLAGS_minloglevel = google::GLOG_FATAL;
  ceres::Solver::Summary first;
  ceres::Solve(solver, &problem, &first);

  // Pass 2: weighted by the inverse RMS of the first pass's residual, from its optimum.
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = u[i] * scales[i];
  std::vector<std::vector<double>> signals;
  if (model.predict(values, signals)) {
    for (std::size_t s = 0; s < weights.size(); ++s) {
      const double r = rms(signals[s], model.measured(s));
      if (r > 0.0 && std::isfinite(r)) weights[s] = 1.0 / r;
    }
  }
  model.set_weights(weights);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  int iterations = static_cast<int>(first.iterations.size() + summary.iterations.size());

  // Pass 3, only when the residual has glitches: without them, reweighted, from pass 2's optimum.
  for (std::size_t i = 0; i < n; ++i) values[i] = u[i] * scales[i];
  bool optimum_runs = model.predict(values, signals);
  if (optimum_runs) result.outliers = exclude_outliers(model, signals, weights);
  if (!result.outliers.empty()) {
    model.set_weights(weights);
    ceres::Solve(solver, &problem, &summary);
    iterations += static_cast<int>(summary.iterations.size());
    for (std::size_t i = 0; i < n; ++i) values[i] = u[i] * scales[i];
    optimum_runs = model.predict(values, signals);
  }
  FLAGS_minloglevel = log_level;

  SolverReport& report = result.solver;
  report.termination = ceres::TerminationTypeToString(summary.termination_type);
  report.message = summary.message;
  report.iterations = iterations;
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  report.residuals = m;
  report.converged = summary.termination_type == ceres::CONVERGENCE &&
                     std::isfinite(summary.final_cost) && start_runs;
  if (!start_runs) report.message = "the model cannot be simulated at the starting values";

  for (std::size_t s = 0; s < model.signal_count(); ++s) {
    SignalFit fit;
    fit.name = model.name(s);
    fit.unit = model.unit(s);
    fit.measured = model.measured(s);
    if (start_runs) fit.initial = initial_signals[s];
    if (optimum_runs) fit.fitted = signals[s];
    fit.rms_initial = start_runs ? rms(fit.initial, fit.measured) : kNaN;
    fit.rms_fitted = optimum_runs ? rms(fit.fitted, fit.measured) : kNaN;
    result.signals.push_back(std::move(fit));
  }
  if (!optimum_runs) report.converged = false;

  std::vector<ParameterEstimate>& estimates = result.estimates;
  for (std::size_t i = 0; i < n; ++i) {
    ParameterEstimate e;
    e.parameter = parameters[i];
    e.estimate = values[i];
    e.standard_error = e.interval_lower = e.interval_upper = kNaN;
    const double span = 1.0e-6 * (parameters[i].upper - parameters[i].lower);
    e.at_bound = values[i] - parameters[i].lower <= span || parameters[i].upper - values[i] <= span;
    estimates.push_back(std::move(e));
  }

  if (report.converged) {
    identification_detail::assess_estimates(problem, blocks, scales, model, summary.final_cost,
                                            options, estimates, report);
  }
  report.simulations = model.simulations();

  result.identified = scenario;
  for (const ParameterEstimate& e : estimates) {
    if (report.converged && e.identifiability == Identifiability::kIdentified) {
      set_field(result.identified, e.parameter.path, format_number(e.estimate));
    }
  }
  return result;
}

std::vector<std::string> update_nominal_model(Scenario& scenario,
                                              std::span<const ParameterEstimate> estimates) {
  std::vector<std::string> set;
  constexpr std::string_view kPlant = "plant.";
  for (const ParameterEstimate& e : estimates) {
    if (e.identifiability != Identifiability::kIdentified) continue;
    if (e.parameter.path.rfind(kPlant, 0) != 0) continue;
    const std::string nominal = "controller.nominal." + e.parameter.path.substr(kPlant.size());
    if (find_field(nominal) == nullptr) continue;
    set_field(scenario, nominal, format_number(e.estimate));
    set.push_back(nominal);
  }
  return set;
}

}  // namespace seaforce
