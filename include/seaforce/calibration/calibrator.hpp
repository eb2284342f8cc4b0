#pragma once
/// Calibration of the model parameters the paper leaves open (friction, filter cut-offs, the
/// hand's impedance, ...) to numbers it reports: weighted least squares on the relative errors of
/// the `fit` targets (calibration_spec.hpp), then the `predict` targets evaluated with the fitted
/// model, which the search never saw.
///
///   cost(x) = sum over fit targets i of (w_i (m_i(x) - p_i) / s_i)^2
///
/// m_i(x) is target i's metric on its run with the parameter values x (sim/experiment_measures.hpp,
/// the code `seaforce reproduce` measures with), p_i the paper's value, s_i its scale, w_i its
/// weight. Every run is deterministic (its seed is the scenario's), so the cost is a deterministic
/// function of x, but not a smooth one at small scale: encoder quantisation, the sign switching of
/// the laws and a reaching time counted in control periods make it rough at the level of 1e-3
/// relative. Hence a derivative-free method of NLopt on the unit box of the parameters
/// (calibration_spec.hpp's from_unit): BOBYQA (Powell's bounded quadratic models, few evaluations
/// per parameter, its initial trust region of 0.15 of the box steps over the roughness), or Sbplx
/// (Rowan's subplex, a Nelder-Mead variant that is slower but tolerates a rougher cost). Ceres'
/// derivatives by finite differences would sample exactly that roughness, and CMA-ES needs
/// several times the evaluations for a problem of a few parameters.
///
/// The budget is shared by the starts: the spec's start, then points drawn uniformly in the unit
/// box from the seed (core/portable_random.hpp). A run that is invalid, diverges or produces a
/// non-finite value makes the evaluation infeasible: its cost is NaN in the result and
/// kInfeasibleCost for the optimiser. The best feasible evaluation is the fit.
///
///   const Calibrator calibrator(load_calibration_spec("configs/calibration/paper.yaml"));
///   CalibrationResult r = calibrator.run();
///   if (!r.ok) ... r.failure;                       // nothing to trust
///   r.targets[i].before, r.targets[i].after;        // shipped model vs fitted model

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seaforce/calibration/calibration_spec.hpp"
#include "seaforce/config/scenario_builder.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {

/// What the optimiser sees for an infeasible evaluation (far above any feasible cost).
inline constexpr double kInfeasibleCost = 1.0e6;

/// The metric values of every target at one point; NaN where not evaluated or not finite.
struct TargetValues {
  std::vector<double> values;         ///< one per target, in the spec's order
  std::vector<std::string> failures;  ///< per target: why there is no value; empty when there is
};

struct CalibrationEvaluation {
  std::size_t index = 0;       ///< 0, 1, ... in evaluation order
  std::size_t start = 0;       ///< which start it belongs to
  std::vector<double> values;  ///< one per parameter [field unit]
  TargetValues targets;        ///< fit targets only (predict targets are NaN)
  double cost = kNaN;          ///< NaN when a fit target has no finite value
  double best_cost_so_far = kNaN;
};

struct StartOutcome {
  std::vector<double> from;  ///< the starting values [field unit]
  std::size_t evaluations = 0;
  std::string termination;  ///< NLopt's result ("MAXEVAL_REACHED", "XTOL_REACHED", ...)
  double best_cost = kNaN;
};

struct TargetOutcome {
  double before = kNaN;  ///< the shipped scenarios (no parameter set) [metric unit]
  double after = kNaN;   ///< the fitted model [metric unit]
  std::string failure_before, failure_after;
  /// (value - paper) / |paper| [-]; NaN without a value.
  double relative_error_before = kNaN, relative_error_after = kNaN;
};

struct CalibrationResult {
  std::vector<double> shipped;  ///< each parameter in the first target's scenario [field unit]
  std::vector<double> start;    ///< the first start [field unit]
  std::vector<double> fitted;   ///< the best feasible evaluation; empty when there is none
  std::vector<CalibrationEvaluation> evaluations;
  std::optional<std::size_t> best;
  std::vector<StartOutcome> starts;
  std::vector<TargetOutcome> targets;  ///< one per target, in the spec's order
  double cost_before = kNaN;           ///< the fit cost of the shipped scenarios
  double cost_after = kNaN;            ///< the fit cost of the fitted model
  bool ok = false;                     ///< a finite fit exists and its targets were evaluated
  std::string failure;                 ///< why not, when !ok
};

class Calibrator {
 public:
  /// Checks the spec: every parameter a numeric field with lower < upper (lower > 0 with log) and
  /// both bounds accepted by every target's scenario, its start inside; every target's file
  /// loading with the parameters at both bounds and its overrides, its metric defined for its run
  /// (a sine reference for the periodic ones, a step and a sliding variable for the reaching
  /// time), a finite paper value, positive scale and weight; unique ids; at least one fit target;
  /// a budget of minimum_budget_per_start() per start; a seed only with starts >= 2. Throws
  /// ConfigError naming the field (e.g. "parameters[1].upper", "targets[3] (low_ila_rms).metric"),
  /// the value and what is allowed.
  explicit Calibrator(CalibrationSpec spec);

  [[nodiscard]] const CalibrationSpec& spec() const noexcept { return spec_; }

  /// The scenario of target t with these parameter values (empty: the shipped file as is).
  /// Throws ConfigError for a value the scenario rejects, or values not one per parameter.
  [[nodiscard]] Scenario scenario(std::size_t target, std::span<const double> values) const;
  /// The metric of the targets with `include` true, at these values (empty: shipped), each run
  /// once however many targets read it. include holds one entry per target (ConfigError
  /// otherwise); a run that fails gives its targets a failure instead of a value.
  [[nodiscard]] TargetValues evaluate(std::span<const double> values,
                                      const std::vector<bool>& include) const;
  /// The weighted sum of squared relative residuals of the fit targets; NaN when one is missing.
  [[nodiscard]] double cost(const TargetValues& values) const;

  /// The search, then the shipped and the fitted model on every target. on_evaluation sees each
  /// evaluation of the search as it is done.
  [[nodiscard]] CalibrationResult run(
      const std::function<void(const CalibrationEvaluation&)>& on_evaluation = {}) const;

 private:
  struct Run {
    std::size_t config = 0;  ///< index into bases_
    std::vector<std::string> overrides;
    double settle_time = 0.0;  ///< [s] where its statistics begin
  };

  CalibrationSpec spec_;
  std::vector<ScenarioBuilder> bases_;  ///< one per distinct config file
  std::vector<std::string> base_files_;
  std::vector<Run> runs_;                ///< distinct (file, overrides)
  std::vector<std::size_t> target_run_;  ///< run of each target
  std::vector<double> shipped_;
};

/// calibrated.yaml: the fitted values as a partial scenario, nested by section, with a header
/// comment saying where they come from. Merged after any scenario file (ScenarioBuilder, or
/// `seaforce reproduce --model`), it gives that scenario the calibrated model.
[[nodiscard]] std::string calibrated_yaml(const CalibrationSpec& spec,
                                          std::span<const double> values, std::string_view header);

}  // namespace seaforce
